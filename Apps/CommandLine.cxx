// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"

#include "ChildProcess.h"
#include "ReaderHazards.h"

#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLMultiBlockDataWriter.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>

namespace globalcube
{
namespace cli
{

Options::Options(const std::vector<std::string>& args, const std::map<std::string, bool>& known)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])))
    {
      const auto it = known.find(arg);
      if (it == known.end())
      {
        throw UsageError("unknown option '" + arg + "'");
      }
      if (it->second)
      {
        if (i + 1 >= args.size())
        {
          throw UsageError("option '" + arg + "' needs a value");
        }
        this->Values[arg] = args[++i];
      }
      else
      {
        this->Values[arg] = "1";
      }
    }
    else
    {
      this->PositionalArguments.push_back(arg);
    }
  }
}

std::string Options::String(const std::string& name, const std::string& fallback) const
{
  const auto it = this->Values.find(name);
  return it == this->Values.end() ? fallback : it->second;
}

double Options::Number(const std::string& name, double fallback) const
{
  const auto it = this->Values.find(name);
  if (it == this->Values.end())
  {
    return fallback;
  }
  std::size_t used = 0;
  double value = 0.0;
  try
  {
    value = std::stod(it->second, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used != it->second.size() || !std::isfinite(value))
  {
    throw UsageError("option '" + name + "' needs a number, not '" + it->second + "'");
  }
  return value;
}

long long Options::Integer(const std::string& name, long long fallback) const
{
  const double value = this->Number(name, static_cast<double>(fallback));
  if (value != std::floor(value) || std::fabs(value) > 9e15)
  {
    throw UsageError("option '" + name + "' needs an integer, not '" + this->String(name) + "'");
  }
  return static_cast<long long>(value);
}

struct ErrorCollector::Internals
{
  std::vector<std::string> Messages;
  vtkNew<vtkCallbackCommand> Callback;
};

ErrorCollector::ErrorCollector()
  : Internal(new Internals)
{
  this->Internal->Callback->SetClientData(this->Internal);
  this->Internal->Callback->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* internal = static_cast<Internals*>(clientData);
      std::string message = callData ? static_cast<const char*>(callData) : "unknown error";
      // VTK prefixes "ERROR: In file, line N\nclass (address): "; keep what follows.
      const std::size_t colon = message.find("): ");
      if (colon != std::string::npos)
      {
        message = message.substr(colon + 3);
      }
      while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
      {
        message.pop_back();
      }
      internal->Messages.push_back(message);
    });
}

ErrorCollector::~ErrorCollector()
{
  delete this->Internal;
}

void ErrorCollector::Watch(vtkAlgorithm* algorithm)
{
  algorithm->AddObserver(vtkCommand::ErrorEvent, this->Internal->Callback);
  algorithm->AddObserver(vtkCommand::WarningEvent, this->Internal->Callback);
}

void ErrorCollector::ThrowIfError(const std::string& context) const
{
  if (!this->Internal->Messages.empty())
  {
    throw UsageError(context + this->Internal->Messages.front());
  }
}

namespace
{
/// Read @p path with VTK's reader; the image as a .vti of our own writer (uncompressed, raw).
std::string ReadAndReencode(const std::string& path)
{
  vtkNew<vtkXMLImageDataReader> reader;
  ErrorCollector errors;
  errors.Watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  errors.ThrowIfError("cannot read '" + path + "': ");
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
  // is parsed.
  // VTK's reader also loops on some malformed files (Fuzz corpus hang-component-count-beyond-int:
  // still in vtkXMLReader::CreateArray after a minute): it gets 5 s of CPU time and 1 s per MiB.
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
  ErrorCollector errors;
  errors.Watch(reader);
  reader->Update();
  errors.ThrowIfError("cannot read '" + path + "': ");
  return reader->GetOutput();
}

void WriteImage(vtkImageData* image, const std::string& path)
{
  const std::string temporary = path + ".partial";
  vtkNew<vtkXMLImageDataWriter> writer;
  ErrorCollector errors;
  errors.Watch(writer);
  writer->SetInputData(image);
  writer->SetFileName(temporary.c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  const int written = writer->Write();
  try
  {
    errors.ThrowIfError("cannot write '" + path + "': ");
  }
  catch (const UsageError&)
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

void WriteMultiBlock(vtkMultiBlockDataSet* hierarchy, const std::string& path)
{
  vtkNew<vtkXMLMultiBlockDataWriter> writer;
  ErrorCollector errors;
  errors.Watch(writer);
  writer->SetInputData(hierarchy);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  const int written = writer->Write();
  errors.ThrowIfError("cannot write '" + path + "': ");
  if (!written)
  {
    throw UsageError("cannot write '" + path + "'");
  }
}

std::string TableCsv(vtkTable* table)
{
  std::ostringstream csv;
  csv.precision(9);
  for (vtkIdType column = 0; column < table->GetNumberOfColumns(); ++column)
  {
    csv << (column ? "," : "") << table->GetColumnName(column);
  }
  csv << "\n";
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    for (vtkIdType column = 0; column < table->GetNumberOfColumns(); ++column)
    {
      csv << (column ? "," : "") << table->GetValue(row, column).ToDouble();
    }
    csv << "\n";
  }
  return csv.str();
}

void WritePng(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw std::runtime_error("cannot write '" + path + "'");
  }
}

void AttachProgressBar(vtkAlgorithm* algorithm, const std::string& label)
{
  struct Bar
  {
    std::string Label;
    std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
    bool Shown = false;
    int Percent = -1;
  };
  auto* bar = new Bar{ label };
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(bar);
  callback->SetClientDataDeleteCallback([](void* data) { delete static_cast<Bar*>(data); });
  callback->SetCallback(
    [](vtkObject* caller, unsigned long event, void* clientData, void*)
    {
      auto* state = static_cast<Bar*>(clientData);
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - state->Start).count();
      if (event == vtkCommand::EndEvent)
      {
        if (state->Shown)
        {
          std::cerr << "\r" << state->Label << " done in " << std::fixed << std::setprecision(1)
                    << seconds << " s" << std::string(30, ' ') << "\n";
        }
        return;
      }
      if (seconds < 1.0)
      {
        return;
      }
      const double fraction = static_cast<vtkAlgorithm*>(caller)->GetProgress();
      if (static_cast<int>(100 * fraction) == state->Percent)
      {
        return;
      }
      state->Shown = true;
      state->Percent = static_cast<int>(100 * fraction);
      const int width = 30;
      const int filled = static_cast<int>(fraction * width);
      std::cerr << "\r" << state->Label << " [" << std::string(filled, '#')
                << std::string(width - filled, '.') << "] " << std::setw(3)
                << static_cast<int>(100 * fraction) << "% " << std::fixed << std::setprecision(1)
                << seconds << " s" << std::flush;
    });
  algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
  algorithm->AddObserver(vtkCommand::EndEvent, callback);
}

namespace
{
std::string JsonString(const std::string& text)
{
  std::ostringstream out;
  out << '"';
  for (char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out << '\\' << c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
          << std::dec;
    }
    else
    {
      out << c;
    }
  }
  out << '"';
  return out.str();
}

std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
  return out.str();
}
} // namespace

std::string SummaryJson(vtkDataObject* data, vtkTable* convergence)
{
  std::ostringstream json;
  json << "{";
  vtkFieldData* fields = data->GetFieldData();
  for (int i = 0; i < fields->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(i);
    json << (i ? ",\n  " : "\n  ") << JsonString(array->GetName()) << ": ";
    if (auto* strings = vtkStringArray::SafeDownCast(array))
    {
      json << JsonString(strings->GetNumberOfValues() ? strings->GetValue(0) : std::string());
    }
    else if (auto* numbers = vtkDataArray::SafeDownCast(array))
    {
      const int components = numbers->GetNumberOfComponents();
      json << (components > 1 ? "[" : "");
      for (int c = 0; c < components; ++c)
      {
        json << (c ? ", " : "") << JsonNumber(numbers->GetComponent(0, c));
      }
      json << (components > 1 ? "]" : "");
    }
    else
    {
      json << "null";
    }
  }
  if (convergence)
  {
    json << ",\n  \"Convergence\": [";
    for (vtkIdType row = 0; row < convergence->GetNumberOfRows(); ++row)
    {
      json << (row ? ",\n    {" : "\n    {");
      for (vtkIdType column = 0; column < convergence->GetNumberOfColumns(); ++column)
      {
        json << (column ? ", " : "") << JsonString(convergence->GetColumnName(column)) << ": "
             << JsonNumber(convergence->GetValue(row, column).ToDouble());
      }
      json << "}";
    }
    json << "\n  ]";
  }
  json << "\n}\n";
  return json.str();
}

void WriteText(const std::string& path, const std::string& text)
{
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary);
    out << text;
    if (!out)
    {
      std::remove(temporary.c_str());
      throw UsageError("cannot write '" + path + "'");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw UsageError("cannot write '" + path + "'");
  }
}

double PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

} // namespace cli
} // namespace globalcube
