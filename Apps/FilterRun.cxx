// SPDX-License-Identifier: BSD-3-Clause
#include "FilterRun.h"

#include "CommandLine.h"
#include "ErrorCollector.h"
#include "Files.h"
#include "ProgressBar.h"
#include "RunSummary.h"

#include "vtkGlobalCubeVolumeAlgorithm.h"

#include <vtkImageData.h>

namespace globalcube
{
namespace cli
{

void AddFilterOptions(CLI::App& command, FilterFiles& files, vtkGlobalCubeVolumeAlgorithm* filter,
  const std::string& result)
{
  using Filter = vtkGlobalCubeVolumeAlgorithm;
  command
    .add_option("IN.vti", files.Input, "the scene: Source and Opacity (and Albedo, Anisotropy)")
    ->required();
  command.add_option("-o", files.Output, result)->required()->type_name("OUT.vti");
  command.add_option("--json", files.Json, "the run summary")->type_name("SUMMARY.json");
  AddSetting(command, "--albedo", filter, &Filter::SetAlbedo, filter->GetAlbedo(),
    "the albedo where the scene has no Albedo array")
    ->check(Interval('[', 0, 1, ']'));
  AddSetting(command, "--opacity-unit-distance", filter, &Filter::SetOpacityUnitDistance,
    filter->GetOpacityUnitDistance(), "the distance Opacity is for (0: the mean voxel spacing)")
    ->check(AtLeast(0));
  AddSetting(command, "--threads", filter, &Filter::SetNumberOfThreads,
    filter->GetNumberOfThreads(), "CPU threads (0: all)")
    ->check(Between(0, MaximumThreads));
}

void RunFilterOnFile(vtkGlobalCubeVolumeAlgorithm* filter, const std::string& command,
  const FilterFiles& files, vtkTable* convergence)
{
  vtkSmartPointer<vtkImageData> image = ReadImage(files.Input);
  filter->SetInputData(image);
  ErrorCollector errors;
  errors.Watch(filter);
  AttachProgressBar(filter, command);
  filter->Update();
  errors.ThrowIfError(command + " '" + files.Input + "': ");
  WriteImage(filter->GetOutput(), files.Output);
  if (!files.Json.empty())
  {
    WriteText(files.Json, SummaryJson(filter->GetOutput(), convergence));
  }
}

} // namespace cli
} // namespace globalcube
