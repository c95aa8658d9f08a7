// SPDX-License-Identifier: BSD-3-Clause
#include "Files.h"

#include "ChildProcess.h"
#include "ErrorCollector.h"
#include "ReaderHazards.h"
#include "UsageError.h"

#include <vtkDelimitedTextWriter.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkTable.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLMultiBlockDataWriter.h>
#include <vtkXMLWriter.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>

namespace globalcube
{
namespace cli
{
namespace
{
/// Read @p path with VTK's reader; the image as a .vti of our own writer (uncompressed, raw).
std::string ReadAndReencode(const std::string& path)
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  UpdateOrThrow(reader, "cannot read '" + path + "': ");
  if (reader->GetErrorCode() != 0 || !reader->GetOutput() ||
    reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    throw UsageError("cannot read '" + path + "': the file is truncated or holds no image");
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(reader->GetOutput());
  writer->WriteToOutputStringOn();
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToNone();
  writer->SetHeaderTypeToUInt64();
  if (!writer->Write())
  {
    throw UsageError("cannot read '" + path + "': its image cannot be passed on");
  }
  return writer->GetOutputString();
}

/**
 * Write @p data to @p file with @p writer (appended, zlib-compressed); the first error it reports
 * is thrown as one about @p path. Returns whether it wrote.
 */
bool WriteXml(
  vtkXMLWriter* writer, vtkDataObject* data, const std::string& file, const std::string& path)
{
  ErrorCollector errors;
  errors.Watch(writer);
  writer->SetInputDataObject(data);
  writer->SetFileName(file.c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  const int written = writer->Write();
  errors.ThrowIfError("cannot write '" + path + "': ");
  return written != 0;
}

/**
 * Let @p write write @p path under a temporary name (it returns whether it succeeded) and give
 * the file its name when it did; otherwise remove it and throw.
 */
void WriteThroughTemporary(
  const std::string& path, const std::function<bool(const std::string& temporary)>& write)
{
  const std::string temporary = path + ".partial";
  bool written = false;
  try
  {
    written = write(temporary);
  }
  catch (const std::exception&)
  {
    std::remove(temporary.c_str());
    throw;
  }
  if (!written || std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw UsageError("cannot write '" + path + "'");
  }
}
} // namespace

vtkSmartPointer<vtkImageData> ReadImage(const std::string& path)
{
  std::ifstream probe(path, std::ios::binary);
  if (!probe)
  {
    throw UsageError("cannot open '" + path + "'");
  }
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    throw UsageError("'" + path + "' is not a VTK XML image data (.vti) file");
  }
  const std::string bytes(
    (std::istreambuf_iterator<char>(probe)), std::istreambuf_iterator<char>());
  const std::string hazard = FindReaderHazard(bytes);
  if (!hazard.empty())
  {
    throw UsageError("cannot read '" + path + "': " + hazard);
  }
  // The reader runs in a child process (ChildProcess.h): here only its well-formed re-encoding
  // is parsed. VTK's reader also loops on some malformed files (Fuzz corpus
  // hang-component-count-beyond-int), so it gets 5 s of CPU time and 1 s per MiB.
  const double cpuSeconds = 5.0 + static_cast<double>(bytes.size()) / (1 << 20);
  std::string image;
  try
  {
    image = RunInChildProcess([&path]() { return ReadAndReencode(path); }, cpuSeconds);
  }
  catch (const ChildProcessFailed& error)
  {
    throw UsageError(error.what());
  }
  catch (const ChildProcessDied& error)
  {
    if (error.Signal == SIGXCPU)
    {
      throw UsageError("cannot read '" + path + "': VTK's XML reader did not finish it in " +
        std::to_string(static_cast<int>(std::ceil(cpuSeconds))) +
        " s of CPU time; the file is malformed");
    }
    throw UsageError("cannot read '" + path + "': VTK's XML reader crashed on it (" + error.what() +
      "); the file is malformed");
  }
  reader->ReadFromInputStringOn();
  reader->SetInputString(image);
  image.clear();
  UpdateOrThrow(reader, "cannot read '" + path + "': ");
  return reader->GetOutput();
}

void WriteImage(vtkImageData* image, const std::string& path)
{
  WriteThroughTemporary(path,
    [image, &path](const std::string& temporary)
    {
      vtkNew<vtkXMLImageDataWriter> writer;
      return WriteXml(writer, image, temporary, path);
    });
}

void WriteMultiBlock(vtkMultiBlockDataSet* hierarchy, const std::string& path)
{
  vtkNew<vtkXMLMultiBlockDataWriter> writer;
  if (!WriteXml(writer, hierarchy, path, path))
  {
    throw UsageError("cannot write '" + path + "'");
  }
}

void WriteText(const std::string& path, const std::string& text)
{
  WriteThroughTemporary(path,
    [&text](const std::string& temporary)
    {
      std::ofstream out(temporary);
      out << text;
      out.close();
      return !out.fail();
    });
}

void WriteCsv(vtkTable* table, const std::string& path)
{
  vtkNew<vtkDelimitedTextWriter> writer;
  writer->SetInputData(table);
  writer->WriteToOutputStringOn();
  if (!writer->Write())
  {
    throw UsageError("cannot write '" + path + "': the table cannot be written as CSV");
  }
  const std::unique_ptr<char[]> csv(writer->RegisterAndGetOutputString());
  WriteText(path, csv ? csv.get() : "");
}

void WritePng(vtkRenderWindow* window, const std::string& path)
{
  WriteThroughTemporary(path,
    [window](const std::string& temporary)
    {
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      writer->SetFileName(temporary.c_str());
      writer->Write();
      return writer->GetErrorCode() == 0;
    });
}

} // namespace cli
} // namespace globalcube
