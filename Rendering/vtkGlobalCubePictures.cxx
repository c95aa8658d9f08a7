// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubePictures.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageSlice.h>
#include <vtkImageSliceMapper.h>
#include <vtkInformation.h>
#include <vtkLookupTable.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
/// The voxels of @p image with their values on points: images with voxels as cells become a grid
/// of their centres.
vtkSmartPointer<vtkImageData> VoxelsAsPoints(vtkImageData* image)
{
  if (image->GetCellData()->GetNumberOfArrays() == 0)
  {
    return image;
  }
  vtkNew<vtkImageData> points;
  int extent[6];
  image->GetExtent(extent);
  double origin[3];
  image->GetOrigin(origin);
  const double* spacing = image->GetSpacing();
  points->SetExtent(extent[0], extent[1] - 1, extent[2], extent[3] - 1, extent[4], extent[5] - 1);
  points->SetSpacing(image->GetSpacing());
  points->SetOrigin(
    origin[0] + 0.5 * spacing[0], origin[1] + 0.5 * spacing[1], origin[2] + 0.5 * spacing[2]);
  points->GetPointData()->ShallowCopy(image->GetCellData());
  return points;
}

/// Outlines of the leaf elements of every level crossed by the plane z = @p z, one actor per level.
void AddLeafOutlines(vtkRenderer* renderer, vtkMultiBlockDataSet* hierarchy, double z)
{
  static const double colours[][3] = { { 1.0, 1.0, 1.0 }, { 0.2, 1.0, 0.2 }, { 1.0, 0.3, 1.0 },
    { 1.0, 1.0, 0.2 }, { 0.2, 1.0, 1.0 } };
  for (unsigned int m = 0; m < hierarchy->GetNumberOfBlocks(); ++m)
  {
    vtkImageData* level = vtkImageData::SafeDownCast(hierarchy->GetBlock(m));
    vtkDataArray* isLeaf = level ? level->GetCellData()->GetArray("IsLeaf") : nullptr;
    if (!isLeaf)
    {
      continue;
    }
    int dimensions[3];
    level->GetDimensions(dimensions);
    const double* origin = level->GetOrigin();
    const double* spacing = level->GetSpacing();
    const int k = static_cast<int>(std::floor((z - origin[2]) / spacing[2]));
    if (k < 0 || k >= dimensions[2] - 1)
    {
      continue;
    }
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    const double above = z + 0.01 * spacing[2]; // in front of the slice, towards the camera
    for (int j = 0; j < dimensions[1] - 1; ++j)
    {
      for (int i = 0; i < dimensions[0] - 1; ++i)
      {
        const vtkIdType cell =
          (static_cast<vtkIdType>(k) * (dimensions[1] - 1) + j) * (dimensions[0] - 1) + i;
        if (isLeaf->GetTuple1(cell) == 0.0)
        {
          continue;
        }
        const double x0 = origin[0] + i * spacing[0], x1 = x0 + spacing[0];
        const double y0 = origin[1] + j * spacing[1], y1 = y0 + spacing[1];
        const vtkIdType first = points->InsertNextPoint(x0, y0, above);
        points->InsertNextPoint(x1, y0, above);
        points->InsertNextPoint(x1, y1, above);
        points->InsertNextPoint(x0, y1, above);
        const vtkIdType square[5] = { first, first + 1, first + 2, first + 3, first };
        lines->InsertNextCell(5, square);
      }
    }
    vtkNew<vtkPolyData> outlines;
    outlines->SetPoints(points);
    outlines->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(outlines);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(const_cast<double*>(colours[m % 5]));
    actor->GetProperty()->SetLineWidth(m == 0 ? 1.0f : 2.0f);
    actor->GetProperty()->SetOpacity(m == 0 ? 0.35 : 0.9);
    renderer->AddActor(actor);
  }
}

/// The array's values (every component), sorted, for percentiles.
double Percentile(vtkDataArray* values, double fraction)
{
  std::vector<double> all;
  all.reserve(static_cast<std::size_t>(values->GetNumberOfValues()));
  for (vtkIdType n = 0; n < values->GetNumberOfTuples(); ++n)
  {
    for (int c = 0; c < values->GetNumberOfComponents(); ++c)
    {
      all.push_back(values->GetComponent(n, c));
    }
  }
  if (all.empty())
  {
    return 0.0;
  }
  const std::size_t index = static_cast<std::size_t>(fraction * (all.size() - 1));
  std::nth_element(all.begin(), all.begin() + index, all.end());
  return all[index];
}
} // namespace

bool vtkGlobalCubeAddSliceView(vtkRenderWindow* window, vtkImageData* input,
  const std::string& arrayName, int sliceNumber, double decades, vtkMultiBlockDataSet* hierarchy,
  std::string& error)
{
  vtkSmartPointer<vtkImageData> image = VoxelsAsPoints(input);
  vtkDataArray* values = image->GetPointData()->GetArray(arrayName.c_str());
  if (!values)
  {
    error = "no array '" + arrayName + "'";
    return false;
  }
  int extent[6];
  image->GetExtent(extent);
  if (sliceNumber < extent[4] || sliceNumber > extent[5])
  {
    error = "the slice must be between " + std::to_string(extent[4]) + " and " +
      std::to_string(extent[5]);
    return false;
  }
  const double top = values->GetRange(0)[1];
  if (!(top > 0.0))
  {
    error = "array '" + arrayName + "' has no positive value to show";
    return false;
  }
  vtkNew<vtkImageData> shown;
  shown->ShallowCopy(image);
  shown->GetPointData()->SetActiveScalars(arrayName.c_str());

  // Logarithmic over `decades` below the maximum: light and shadow differ by orders of magnitude.
  vtkNew<vtkLookupTable> colours;
  colours->SetScaleToLog10();
  colours->SetTableRange(top * std::pow(10.0, -decades), top);
  colours->SetHueRange(0.667, 0.0);
  colours->SetBelowRangeColor(0.0, 0.0, 0.0, 1.0);
  colours->UseBelowRangeColorOn();
  colours->Build();
  vtkNew<vtkImageSliceMapper> mapper;
  mapper->SetInputData(shown);
  mapper->SetOrientationToZ();
  mapper->SetSliceNumber(sliceNumber);
  vtkNew<vtkImageSlice> sliceProp;
  sliceProp->SetMapper(mapper);
  sliceProp->GetProperty()->SetLookupTable(colours);
  sliceProp->GetProperty()->UseLookupTableScalarRangeOn();
  sliceProp->GetProperty()->SetInterpolationTypeToNearest();
  vtkNew<vtkScalarBarActor> legend;
  legend->SetLookupTable(colours);
  legend->SetTitle((arrayName + (values->GetNumberOfComponents() > 1 ? " R" : "")).c_str());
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
  if (hierarchy)
  {
    const double z = shown->GetOrigin()[2] + sliceNumber * shown->GetSpacing()[2];
    AddLeafOutlines(renderer, hierarchy, z);
  }
  renderer->SetViewport(0.0, 0.0, 0.8, 1.0);
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.35);
  vtkNew<vtkRenderer> legendRenderer;
  legendRenderer->AddViewProp(legend);
  legendRenderer->SetViewport(0.8, 0.0, 1.0, 1.0);
  window->AddRenderer(renderer);
  window->AddRenderer(legendRenderer);
  return true;
}

bool vtkGlobalCubeAddVolumeView(vtkRenderWindow* window, vtkImageData* input,
  const std::string& colourArray, const std::string& opacityArray, double exposure,
  std::string& error)
{
  vtkSmartPointer<vtkImageData> image = VoxelsAsPoints(input);
  vtkDataArray* colour = image->GetPointData()->GetArray(colourArray.c_str());
  vtkDataArray* opacity = image->GetPointData()->GetArray(opacityArray.c_str());
  if (!colour || !opacity)
  {
    error = "no array '" + (colour ? opacityArray : colourArray) + "'";
    return false;
  }
  // RGBA voxels: the tone-mapped colour and the opacity per voxel (channel 0).
  const double scale = exposure / std::max(Percentile(colour, 0.99), 1e-30);
  const int components = colour->GetNumberOfComponents();
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType n = 0; n < image->GetNumberOfPoints(); ++n)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double value = colour->GetComponent(n, components == 3 ? c : 0);
      rgba->SetComponent(n, c, 255.0 * -std::expm1(-scale * std::max(0.0, value)));
    }
    rgba->SetComponent(n, 3, 255.0 * std::min(1.0, std::max(0.0, opacity->GetComponent(n, 0))));
  }
  vtkNew<vtkImageData> voxels;
  voxels->CopyStructure(image);
  voxels->GetPointData()->SetScalars(rgba);

  vtkNew<vtkVolumeProperty> property;
  property->IndependentComponentsOff();
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkPiecewiseFunction> alpha;
  alpha->AddPoint(0.0, 0.0);
  alpha->AddPoint(255.0, 1.0);
  property->SetScalarOpacity(alpha);
  // The opacity is per voxel: one voxel edge is its unit distance.
  property->SetScalarOpacityUnitDistance(image->GetSpacing()[0]);
  vtkNew<vtkSmartVolumeMapper> mapper;
  mapper->SetInputData(voxels);
  mapper->SetBlendModeToComposite();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.05, 0.05, 0.08);
  double bounds[6];
  voxels->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double size = std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre[0], centre[1], centre[2]);
  camera->SetPosition(centre[0] + 0.4 * size, centre[1] - 2.2 * size, centre[2] + 0.9 * size);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCameraClippingRange();
  window->AddRenderer(renderer);
  return true;
}
