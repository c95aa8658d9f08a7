// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube picture`: a picture of a result rendered on the headless window
 * (vtkGlobalCubeOffscreenWindow) and written as PNG -- a colour-mapped z slice of a per-voxel
 * array with its legend, optionally with the hierarchy's elements over it, or a volume rendering
 * of the radiosity (vtkGlobalCubePictures.h).
 */
#include "Commands.h"

#include "CommandLine.h"
#include "ErrorCollector.h"
#include "Files.h"

#include "vtkGlobalCubeOffscreenWindow.h"
#include "vtkGlobalCubePictures.h"

#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLMultiBlockDataReader.h>

#include <fstream>
#include <memory>

namespace globalcube
{
/// What `picture --view` draws.
enum class PictureView
{
  Slice, ///< a colour-mapped z slice with its legend
  Volume ///< the radiosity volume-rendered
};

template <>
struct ChoiceNames<PictureView>
{
  static constexpr std::array<const char*, 2> Names = { "Slice", "Volume" };
};

namespace cli
{
namespace
{
struct PictureRun
{
  std::string Input;
  std::string ArrayName;
  std::string Output;
  PictureView View = PictureView::Slice;
  Device TheDevice = Device::Software;
  int Size = 640;
  int Slice = -1; ///< the middle slice where none is given
  double Decades = 4.0;
  std::string Hierarchy;
  std::string Opacity = "Opacity";
  double Exposure = 20.0;
};

/// The hierarchy written by `solve --hierarchy`; a missing or other file throws UsageError.
vtkSmartPointer<vtkMultiBlockDataSet> ReadHierarchy(const std::string& path)
{
  if (!std::ifstream(path))
  {
    throw UsageError("cannot open '" + path + "'");
  }
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(path.c_str());
  UpdateOrThrow(reader, "cannot read '" + path + "': ");
  vtkSmartPointer<vtkMultiBlockDataSet> hierarchy =
    vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!hierarchy || hierarchy->GetNumberOfBlocks() == 0)
  {
    throw UsageError("'" + path + "' holds no hierarchy (write one with solve --hierarchy)");
  }
  return hierarchy;
}

void Picture(const PictureRun& run)
{
  vtkSmartPointer<vtkImageData> image = ReadImage(run.Input);
  vtkSmartPointer<vtkMultiBlockDataSet> hierarchy;
  if (!run.Hierarchy.empty())
  {
    hierarchy = ReadHierarchy(run.Hierarchy);
  }
  int extent[6];
  image->GetExtent(extent);
  const bool slice = run.View == PictureView::Slice;

  std::string error;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> window;
  const int width = slice ? run.Size * 5 / 4 : run.Size;
  window.TakeReference(vtkGlobalCubeOffscreenWindow::NewHeadless(
    static_cast<int>(run.TheDevice), width, run.Size, &error));
  if (!window)
  {
    throw std::runtime_error("no headless OpenGL window: " + error);
  }
  const bool shown = slice
    ? vtkGlobalCubeAddSliceView(window, image, run.ArrayName,
        run.Slice >= 0 ? run.Slice : (extent[4] + extent[5]) / 2, run.Decades, hierarchy, error)
    : vtkGlobalCubeAddVolumeView(window, image, run.ArrayName, run.Opacity, run.Exposure, error);
  if (!shown)
  {
    throw UsageError("'" + run.Input + "': " + error);
  }
  window->Render();
  WritePng(window, run.Output);
}
} // namespace

void AddPictureCommand(CLI::App& program)
{
  auto run = std::make_shared<PictureRun>();
  CLI::App* picture = AddCommand(program, "picture",
    "A slice or a volume rendering of a result, drawn headless, as PNG.",
    [run]() { Picture(*run); });
  picture->add_option("IN.vti", run->Input, "the result (or the scene)")->required();
  picture->add_option("ARRAY", run->ArrayName, "the array drawn (e.g. IncidentRadiation)")
    ->required();
  picture->add_option("-o", run->Output, "the picture")->required()->type_name("OUT.png");
  AddChoiceOption(*picture, "--view", run->View, "a slice or a volume rendering");
  AddChoiceOption(*picture, "--device", run->TheDevice, "the headless window's device");
  AddOption(*picture, "--size", run->Size, "the picture's height in pixels")
    ->check(Between(64, 8192));
  AddOption(*picture, "--slice", run->Slice, "slice: the z index (default: the middle)")
    ->default_str("")
    ->check(AtLeast(0));
  AddOption(*picture, "--decades", run->Decades, "slice: decades of the log colour scale")
    ->check(Interval('(', 0, 30, ']'));
  picture->add_option("--hierarchy", run->Hierarchy, "slice: the hierarchy drawn over it")
    ->type_name("H.vtm");
  AddOption(*picture, "--opacity", run->Opacity, "volume: the array of the voxels' opacity");
  AddOption(
    *picture, "--exposure", run->Exposure, "volume: the tone map 1 - exp(-exposure value / p99)")
    ->check(Interval('(', 0, 1e6, ')'));
}

} // namespace cli
} // namespace globalcube
