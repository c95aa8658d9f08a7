// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FuzzImageInput.cxx
 * libFuzzer target over the command line's input path: every input is the content of a .vti file,
 * read by globalcube::cli::ReadImage (Apps/Common/Files.cxx, compiled in) exactly as
 * `globalcube solve` reads its input file, and an image that reads is solved by
 * vtkGlobalCubeRadiosity on the CPU backend, flat and with one hierarchy level. Whatever the bytes,
 * the run must end in a UsageError, in filter errors with no output, or in finite results: a
 * crash, a hang, an uncaught exception or a NaN/Inf in the outputs (abort() here) is a bug, and
 * libFuzzer keeps the input that did it. The corpus holds such inputs: ReadImage refuses the VTK
 * reader crashes (Apps/Common/ReaderHazards.h; any other reader crash ends in ReadImage's child
 * process, Apps/Common/ChildProcess.h), and the solver handles Anisotropy near +-1 and Sources near
 * the float range.
 *
 * The file goes through a real temporary file (not vtkXMLReader's input string) because
 * ReadImage's own checks (cannot open, not a .vti file) work on the path.
 */
#include "Files.h"
#include "UsageError.h"
#include "vtkGlobalCubeRadiosity.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace
{
// Larger images only make inputs slower, not different: each input must run in milliseconds.
constexpr vtkIdType MaximumPoints = 4096;

std::string InputPath;

void RemoveInputFile()
{
  if (!InputPath.empty())
  {
    std::remove(InputPath.c_str());
  }
}

/// The result array @p name of @p output (point or cell data), or null.
vtkDataArray* GetResult(vtkImageData* output, const char* name)
{
  vtkDataArray* array = output->GetPointData()->GetArray(name);
  return array ? array : output->GetCellData()->GetArray(name);
}

/// Print what went wrong and abort, for libFuzzer to keep the input.
[[noreturn]] void Fail(const std::string& what, int levels)
{
  std::fprintf(stderr, "FuzzImageInput: HierarchyLevels %d: %s\n", levels, what.c_str());
  std::abort();
}

void Solve(vtkImageData* image, int levels)
{
  vtkNew<vtkGlobalCubeRadiosity> radiosity;
  radiosity->SetBackendToCPU();
  radiosity->SetNumberOfThreads(1); // reproducible, and libFuzzer's timeout sees one thread
  radiosity->SetFrameBufferSize(2);
  radiosity->SetMaximumIterations(4);
  radiosity->SetHierarchyLevels(levels);
  radiosity->SetFinalGathers(1);
  // The estimate of a run that is too large is refused (an error) instead of allocated.
  radiosity->SetMemoryLimit(64.0);
  radiosity->SetInputData(image);
  // Its errors are counted (the command line prints the first); warnings go nowhere.
  int errors = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  radiosity->AddObserver(vtkCommand::ErrorEvent, onError);
  vtkNew<vtkCallbackCommand> onWarning;
  radiosity->AddObserver(vtkCommand::WarningEvent, onWarning);
  radiosity->Update();
  const bool refused = errors > 0;
  if (errors > 1)
  {
    Fail(std::to_string(errors) + " errors for one run", levels);
  }

  // Refused input gives one error and no output; accepted input all four results, finite.
  vtkImageData* output = radiosity->GetOutput();
  for (const char* name : { "Radiosity", "RadiosityFaces", "IncidentRadiation", "AbsorbedPower" })
  {
    vtkDataArray* array = GetResult(output, name);
    if (refused)
    {
      if (array)
      {
        Fail(std::string("an error, and yet an output with ") + name, levels);
      }
      continue;
    }
    if (!array)
    {
      Fail(std::string("no error, and no ") + name + " in the output", levels);
    }
    const int components = array->GetNumberOfComponents();
    for (vtkIdType tuple = 0; tuple < array->GetNumberOfTuples(); ++tuple)
    {
      for (int component = 0; component < components; ++component)
      {
        const double value = array->GetComponent(tuple, component);
        if (!std::isfinite(value))
        {
          Fail(std::string(name) + "[" + std::to_string(tuple) + "][" + std::to_string(component) +
              "] = " + std::to_string(value),
            levels);
        }
      }
    }
  }
}
} // namespace

/**
 * LeakSanitizer: VTK 9.2's vtkXMLStructuredDataReader::ReadSubExtent leaks its array iterators
 * (and through them the arrays) whenever it fails to read a piece ("Error reading extent ... from
 * piece 0"); ReadImage reports the error and the command exits, so that is not a bug here.
 */
extern "C" const char* __lsan_default_suppressions()
{
  return "leak:vtkXMLStructuredDataReader::ReadSubExtent\n";
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // As the command line: errors are collected from the algorithms, nothing goes to the terminal.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  const char* directory = std::getenv("TMPDIR");
  InputPath = std::string(directory && *directory ? directory : "/tmp") + "/globalcube-fuzz-" +
    std::to_string(static_cast<long long>(getpid())) + ".vti";
  std::atexit(RemoveInputFile);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  {
    std::ofstream file(InputPath, std::ios::binary | std::ios::trunc);
    file << bytes;
    if (!file)
    {
      std::fprintf(stderr, "FuzzImageInput: cannot write '%s'\n", InputPath.c_str());
      std::abort();
    }
  }
  vtkSmartPointer<vtkImageData> image;
  try
  {
    image = globalcube::cli::ReadImage(InputPath);
  }
  catch (const globalcube::cli::UsageError&)
  {
    return 0; // the command line prints it as one line and exits 1
  }
  if (image->GetNumberOfPoints() > MaximumPoints)
  {
    return 0;
  }
  Solve(image, 0);
  Solve(image, 1);
  return 0;
}
