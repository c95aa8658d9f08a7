// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Files.h
 * The files the command-line programs read and write, each failure a UsageError of one line: the
 * input .vti (read in a child process, ChildProcess.h), and the outputs, each written under a
 * temporary name and renamed when complete, so that a failed run leaves no file behind.
 */
#ifndef globalcube_Files_h
#define globalcube_Files_h

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;
class vtkMultiBlockDataSet;
class vtkRenderWindow;
class vtkTable;

namespace globalcube
{
namespace cli
{

/// Read a .vti file; a missing, unreadable, truncated or non-VTI file throws UsageError.
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path);
/// Write @p image to @p path (.vti, appended, zlib).
void WriteImage(vtkImageData* image, const std::string& path);
/// Write the blocks of @p hierarchy to @p path (.vtm, its pieces in a folder beside it).
void WriteMultiBlock(vtkMultiBlockDataSet* hierarchy, const std::string& path);
/// Write @p text to @p path.
void WriteText(const std::string& path, const std::string& text);
/**
 * Write @p table to @p path as CSV (vtkDelimitedTextWriter): a header row of the column names,
 * numbers to 6 significant digits, the names and strings in double quotes (a renderer's name
 * holds commas).
 */
void WriteCsv(vtkTable* table, const std::string& path);
/// Write what @p window shows to @p path as PNG.
void WritePng(vtkRenderWindow* window, const std::string& path);

} // namespace cli
} // namespace globalcube

#endif
