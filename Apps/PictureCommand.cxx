// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube picture`: a colour-mapped z slice of a per-voxel array, with a colour legend,
 * rendered on the headless window (vtkGlobalCubeOffscreenWindow) and written as PNG.
 */
#include "CommandLine.h"

#include "vtkGlobalCubeOffscreenWindow.h"

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellDataToPointData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageSlice.h>
#include <vtkImageSliceMapper.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>

namespace globalcube
{
namespace cli
{

int Picture(const std::vector<std::string>& args)
{
  const Options options(args,
    { { "-o", true }, { "--slice", true }, { "--decades", true }, { "--device", true },
      { "--size", true } });
  if (options.Positional().size() != 2 || !options.Has("-o"))
  {
    throw UsageError("expected: picture IN.vti ARRAY -o OUT.png");
  }
  const std::string arrayName = options.Positional()[1];
  const std::string output = options.String("-o");
  vtkSmartPointer<vtkImageData> image = ReadImage(options.Positional()[0]);
  if (image->GetCellData()->GetArray(arrayName.c_str()))
  {
    // Voxels as cells: show their values on the points of a grid shifted by half a voxel.
    vtkNew<vtkImageData> points;
    points->CopyStructure(image);
    int extent[6];
    image->GetExtent(extent);
    double origin[3];
    image->GetOrigin(origin);
    const double* spacing = image->GetSpacing();
    points->SetExtent(extent[0], extent[1] - 1, extent[2], extent[3] - 1, extent[4], extent[5] - 1);
    points->SetOrigin(
      origin[0] + 0.5 * spacing[0], origin[1] + 0.5 * spacing[1], origin[2] + 0.5 * spacing[2]);
    points->GetPointData()->ShallowCopy(image->GetCellData());
    image = points;
  }
  vtkDataArray* values = image->GetPointData()->GetArray(arrayName.c_str());
  if (!values)
  {
    throw UsageError("'" + options.Positional()[0] + "' has no array '" + arrayName + "'");
  }
  const double decades = options.Number("--decades", 4.0);
  if (!(decades > 0.0 && decades <= 30.0))
  {
    throw UsageError("--decades must be in (0, 30]");
  }
  int extent[6];
  image->GetExtent(extent);
  const long long slice = options.Integer("--slice", (extent[4] + extent[5]) / 2);
  if (slice < extent[4] || slice > extent[5])
  {
    throw UsageError(
      "--slice must be between " + std::to_string(extent[4]) + " and " + std::to_string(extent[5]));
  }
  const long long size = options.Integer("--size", 640);
  if (size < 64 || size > 8192)
  {
    throw UsageError("--size must be between 64 and 8192 pixels");
  }
  image->GetPointData()->SetActiveScalars(arrayName.c_str());
  const double top = values->GetRange(0)[1];
  if (!(top > 0.0))
  {
    throw UsageError("array '" + arrayName + "' has no positive value to show");
  }

  // Logarithmic over --decades below the maximum: light and shadow differ by orders of magnitude.
  vtkNew<vtkLookupTable> colours;
  colours->SetScaleToLog10();
  colours->SetTableRange(top * std::pow(10.0, -decades), top);
  colours->SetHueRange(0.667, 0.0);
  colours->SetBelowRangeColor(0.0, 0.0, 0.0, 1.0);
  colours->UseBelowRangeColorOn();
  colours->Build();
  vtkNew<vtkImageSliceMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetOrientationToZ();
  mapper->SetSliceNumber(static_cast<int>(slice));
  vtkNew<vtkImageSlice> sliceProp;
  sliceProp->SetMapper(mapper);
  sliceProp->GetProperty()->SetLookupTable(colours);
  sliceProp->GetProperty()->UseLookupTableScalarRangeOn();
  sliceProp->GetProperty()->SetInterpolationTypeToNearest();
  vtkNew<vtkScalarBarActor> legend;
  legend->SetLookupTable(colours);
  legend->SetTitle(
    (arrayName + (values->GetNumberOfComponents() > 1 ? " (channel 0)" : "")).c_str());
  legend->SetNumberOfLabels(static_cast<int>(std::min(decades, 8.0)) + 1);
  legend->SetLabelFormat("%.1e");
  legend->SetPosition(0.05, 0.1);
  legend->SetWidth(0.8);
  legend->SetHeight(0.8);
  legend->GetTitleTextProperty()->SetFontSize(14);
  legend->UnconstrainedFontSizeOn();

  // The slice fills a square on the left, the legend the strip on the right.
  vtkNew<vtkRenderer> renderer;
  renderer->AddViewProp(sliceProp);
  renderer->SetViewport(0.0, 0.0, 0.8, 1.0);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.35);
  vtkNew<vtkRenderer> legendRenderer;
  legendRenderer->AddViewProp(legend);
  legendRenderer->SetViewport(0.8, 0.0, 1.0, 1.0);

  std::string error;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> window;
  window.TakeReference(
    vtkGlobalCubeOffscreenWindow::NewHeadless(ParseDevice(options.String("--device", "software")),
      static_cast<int>(size * 5 / 4), static_cast<int>(size), &error));
  if (!window)
  {
    throw std::runtime_error("no headless OpenGL window: " + error);
  }
  window->AddRenderer(renderer);
  window->AddRenderer(legendRenderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(output.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw std::runtime_error("cannot write '" + output + "'");
  }
  return 0;
}

} // namespace cli
} // namespace globalcube
