// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReaderHazards.h
 * .vti files that VTK 9.2's vtkXMLImageDataReader (ParaView 5.11's) does not survive, recognised
 * before it reads them (found by Fuzz.ImageInput): it crashes (SIGSEGV in
 * vtkXMLStructuredDataReader::ReadSubExtent) on a Piece whose Extent is not inside the
 * WholeExtent or whose CellData holds two arrays of one name, and on an ascii array shorter than
 * its tuples (vtkXMLDataReader::ReadPieceData); and it allocates whatever the
 * header of a compressed array announces (one word per block) before reading any of it, so a
 * file of 1 KiB can make it take 16 GiB.
 *
 * These are refused with a reason that names the fault. Every other crash of the reader ends in
 * the child process the command line reads in (ChildProcess.h), with a generic reason.
 */
#ifndef globalcube_ReaderHazards_h
#define globalcube_ReaderHazards_h

#include <string>

namespace globalcube
{
namespace cli
{

/// What in @p bytes (a .vti file's content) the reader would not survive; empty if nothing.
std::string FindReaderHazard(const std::string& bytes);

} // namespace cli
} // namespace globalcube

#endif
