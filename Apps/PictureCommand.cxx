// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube picture`: a picture of a result rendered on the headless window
 * (vtkGlobalCubeOffscreenWindow) and written as PNG -- a colour-mapped z slice of a per-voxel
 * array with its legend, optionally with the hierarchy's elements over it, or a volume rendering
 * of the radiosity (vtkGlobalCubePictures.h).
 */
#include "CommandLine.h"

#include "vtkGlobalCubeOffscreenWindow.h"
#include "vtkGlobalCubePictures.h"

#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLMultiBlockDataReader.h>

#include <fstream>

namespace globalcube
{
namespace cli
{
namespace
{
/// The hierarchy written by `solve --hierarchy`; a missing or other file throws UsageError.
vtkSmartPointer<vtkMultiBlockDataSet> ReadHierarchy(const std::string& path)
{
  if (!std::ifstream(path))
  {
    throw UsageError("cannot open '" + path + "'");
  }
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  ErrorCollector errors;
  errors.Watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  errors.ThrowIfError("cannot read '" + path + "': ");
  vtkSmartPointer<vtkMultiBlockDataSet> hierarchy =
    vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!hierarchy || hierarchy->GetNumberOfBlocks() == 0)
  {
    throw UsageError("'" + path + "' holds no hierarchy (write one with solve --hierarchy)");
  }
  return hierarchy;
}
} // namespace

int Picture(const std::vector<std::string>& args)
{
  const Options options(args,
    { { "-o", true }, { "--slice", true }, { "--decades", true }, { "--device", true },
      { "--size", true }, { "--view", true }, { "--hierarchy", true }, { "--opacity", true },
      { "--exposure", true } });
  if (options.Positional().size() != 2 || !options.Has("-o"))
  {
    throw UsageError("expected: picture IN.vti ARRAY -o OUT.png");
  }
  const std::string arrayName = options.Positional()[1];
  const std::string output = options.String("-o");
  const std::string view = options.String("--view", "slice");
  if (view != "slice" && view != "volume")
  {
    throw UsageError("--view must be slice or volume, not '" + view + "'");
  }
  const double decades = options.Number("--decades", 4.0);
  if (!(decades > 0.0 && decades <= 30.0))
  {
    throw UsageError("--decades must be in (0, 30]");
  }
  const double exposure = options.Number("--exposure", 20.0);
  if (!(exposure > 0.0 && exposure < 1e6))
  {
    throw UsageError("--exposure must be in (0, 1e6)");
  }
  const long long size = options.Integer("--size", 640);
  if (size < 64 || size > 8192)
  {
    throw UsageError("--size must be between 64 and 8192 pixels");
  }
  vtkSmartPointer<vtkImageData> image = ReadImage(options.Positional()[0]);
  vtkSmartPointer<vtkMultiBlockDataSet> hierarchy;
  if (options.Has("--hierarchy"))
  {
    hierarchy = ReadHierarchy(options.String("--hierarchy"));
  }
  int extent[6];
  image->GetExtent(extent);
  const int middle = (extent[4] + extent[5]) / 2;

  std::string error;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> window;
  const int width = static_cast<int>(view == "slice" ? size * 5 / 4 : size);
  window.TakeReference(vtkGlobalCubeOffscreenWindow::NewHeadless(
    static_cast<int>(options.Choose("--device", globalcube::Device::Software)), width,
    static_cast<int>(size), &error));
  if (!window)
  {
    throw std::runtime_error("no headless OpenGL window: " + error);
  }
  const bool shown = view == "slice"
    ? vtkGlobalCubeAddSliceView(window, image, arrayName,
        static_cast<int>(options.Integer("--slice", middle)), decades, hierarchy, error)
    : vtkGlobalCubeAddVolumeView(
        window, image, arrayName, options.String("--opacity", "Opacity"), exposure, error);
  if (!shown)
  {
    throw UsageError("'" + options.Positional()[0] + "': " + error);
  }
  window->Render();
  WritePng(window, output);
  return 0;
}

} // namespace cli
} // namespace globalcube
