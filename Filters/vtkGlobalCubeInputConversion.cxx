// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeInputConversion.h"

#include <vtkArrayDispatch.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkDataObject.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace
{
/// "voxel 12 (i, j, k) = (2, 1, 0)"
std::string DescribeVoxel(vtkIdType voxel, const std::array<int, 3>& voxels)
{
  std::ostringstream text;
  text << "voxel " << voxel << " (i, j, k) = (" << voxel % voxels[0] << ", "
       << (voxel / voxels[0]) % voxels[1] << ", "
       << voxel / (static_cast<vtkIdType>(voxels[0]) * voxels[1]) << ")";
  return text.str();
}

/// Check an array's association, size and components; on success returns "".
std::string CheckArray(
  const char* role, vtkDataArray* array, int association, const vtkGlobalCubeInputLayout& layout)
{
  std::ostringstream error;
  const char* name = array->GetName() ? array->GetName() : "(unnamed)";
  const vtkIdType voxels =
    static_cast<vtkIdType>(layout.Voxels[0]) * layout.Voxels[1] * layout.Voxels[2];
  if (association != layout.Association)
  {
    error << role << " array '" << name << "' is " << (association == 0 ? "point" : "cell")
          << " data but Source is " << (layout.Association == 0 ? "point" : "cell")
          << " data: all arrays must have the same association";
  }
  else if (array->GetNumberOfComponents() != 1 && array->GetNumberOfComponents() != 3)
  {
    error << role << " array '" << name << "' has " << array->GetNumberOfComponents()
          << " components: 1 (gray) or 3 (RGB) are accepted";
  }
  else if (array->GetNumberOfTuples() != voxels)
  {
    error << role << " array '" << name << "' has " << array->GetNumberOfTuples() << " tuples for "
          << voxels << " voxels";
  }
  return error.str();
}

/// Copies one array into the medium's channel layout, applying Convert to every value; Valid
/// returns "" or the reason a value is out of range. The array's own value type is read directly
/// (vtkArrayDispatch), without a virtual call per value.
template <typename Valid, typename Convert>
struct ReadChannelsWorker
{
  const char* Role;
  int Channels;
  const std::array<int, 3>& Voxels;
  std::vector<float>& Values;
  Valid IsValid;
  Convert Converted;
  std::string Problem;

  template <typename ArrayType>
  void operator()(ArrayType* array)
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    const int components = static_cast<int>(tuples.GetTupleSize());
    vtkIdType t = 0;
    for (const auto tuple : tuples)
    {
      for (int c = 0; c < this->Channels; ++c)
      {
        const int component = components == 1 ? 0 : c;
        const double value = static_cast<double>(tuple[component]);
        const std::string problem = this->IsValid(value);
        if (!problem.empty())
        {
          std::ostringstream error;
          error << this->Role << " array '" << (array->GetName() ? array->GetName() : "(unnamed)")
                << "' component " << component << " has value " << value << " at "
                << DescribeVoxel(t, this->Voxels) << ": " << problem;
          this->Problem = error.str();
          return;
        }
        this->Values[t * this->Channels + c] = this->Converted(value);
      }
      ++t;
    }
  }
};

template <typename Valid, typename Convert>
std::string ReadChannels(const char* role, vtkDataArray* array, int channels,
  const std::array<int, 3>& voxels, std::vector<float>& values, Valid valid, Convert convert)
{
  ReadChannelsWorker<Valid, Convert> worker{ role, channels, voxels, values, valid, convert, {} };
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker))
  {
    worker(array); // a value type the dispatcher does not list: through vtkDataArray
  }
  return worker.Problem;
}
} // namespace

std::string vtkGlobalCubeListArrays(vtkImageData* image)
{
  std::ostringstream text;
  auto list = [&text](const char* kind, vtkFieldData* data)
  {
    text << kind << ": ";
    if (data->GetNumberOfArrays() == 0)
    {
      text << "none";
    }
    for (int i = 0; i < data->GetNumberOfArrays(); ++i)
    {
      const char* name = data->GetArrayName(i);
      text << (i ? ", " : "") << "'" << (name ? name : "(unnamed)") << "'";
    }
  };
  list("point arrays", image->GetPointData());
  text << "; ";
  list("cell arrays", image->GetCellData());
  return text.str();
}

std::string vtkGlobalCubeConvertInput(vtkImageData* image, const vtkGlobalCubeInputArrays& arrays,
  double defaultAlbedo, double opacityUnitDistance, globalcube::Medium& medium,
  vtkGlobalCubeInputLayout& layout)
{
  std::ostringstream error;
  if (!image || image->GetNumberOfPoints() == 0)
  {
    return "the input image is empty";
  }
  if (!arrays.Source || !arrays.Opacity)
  {
    error << "the input has no " << (!arrays.Source ? "Source" : "Opacity") << " array selected ("
          << vtkGlobalCubeListArrays(image) << ")";
    return error.str();
  }
  double spacing[3];
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
    {
      error << "the image spacing (" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
            << ") must be finite and > 0 along every axis";
      return error.str();
    }
  }
  if (!(defaultAlbedo >= 0.0 && defaultAlbedo <= 1.0))
  {
    error << "the Albedo parameter " << defaultAlbedo << " is outside [0, 1]";
    return error.str();
  }
  if (!(opacityUnitDistance >= 0.0) || !std::isfinite(opacityUnitDistance))
  {
    error << "OpacityUnitDistance " << opacityUnitDistance << " must be finite and >= 0";
    return error.str();
  }

  int dimensions[3];
  image->GetDimensions(dimensions);
  layout.Association = arrays.SourceAssociation;
  for (int a = 0; a < 3; ++a)
  {
    // Cell data of an image that is flat along an axis still has one layer of voxels there.
    layout.Voxels[a] = layout.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS
      ? dimensions[a]
      : std::max(1, dimensions[a] - 1);
  }
  const struct
  {
    const char* Role;
    vtkDataArray* Array;
    int Association;
  } selected[] = { { "Source", arrays.Source, arrays.SourceAssociation },
    { "Opacity", arrays.Opacity, arrays.OpacityAssociation },
    { "Albedo", arrays.Albedo, arrays.AlbedoAssociation },
    { "Anisotropy", arrays.Anisotropy, arrays.AnisotropyAssociation } };
  for (const auto& entry : selected)
  {
    if (entry.Array)
    {
      const std::string problem = CheckArray(entry.Role, entry.Array, entry.Association, layout);
      if (!problem.empty())
      {
        return problem;
      }
    }
  }

  layout.OpacityUnitDistance =
    opacityUnitDistance > 0.0 ? opacityUnitDistance : (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  int channels = 1;
  for (vtkDataArray* array : { arrays.Source, arrays.Opacity, arrays.Albedo, arrays.Anisotropy })
  {
    if (array && array->GetNumberOfComponents() == 3)
    {
      channels = 3;
    }
  }
  medium = globalcube::Medium(layout.Voxels, { spacing[0], spacing[1], spacing[2] }, channels);

  // Sources above MaximumSource could make a single-precision output overflow to infinity.
  auto sourceRange = [](double v)
  {
    return std::isfinite(v) && v >= 0.0 && v <= globalcube::Medium::MaximumSource
      ? std::string()
      : std::string("must be finite, >= 0 and at most 1e30");
  };
  auto unitInterval = [](double v)
  { return v >= 0.0 && v <= 1.0 ? std::string() : std::string("must be in [0, 1]"); };
  const double unit = layout.OpacityUnitDistance;
  std::string problem = ReadChannels("Source", arrays.Source, channels, layout.Voxels,
    medium.Emission, sourceRange, [](double v) { return static_cast<float>(v); });
  if (problem.empty())
  {
    problem = ReadChannels("Opacity", arrays.Opacity, channels, layout.Voxels, medium.Extinction,
      unitInterval,
      [unit](double v) { return globalcube::Medium::ExtinctionFromOpacity(v, unit); });
  }
  if (problem.empty() && arrays.Albedo)
  {
    problem = ReadChannels("Albedo", arrays.Albedo, channels, layout.Voxels, medium.Albedo,
      unitInterval, [](double v) { return static_cast<float>(v); });
  }
  else if (problem.empty())
  {
    std::fill(medium.Albedo.begin(), medium.Albedo.end(), static_cast<float>(defaultAlbedo));
  }
  if (problem.empty() && arrays.Anisotropy)
  {
    problem = ReadChannels(
      "Anisotropy", arrays.Anisotropy, channels, layout.Voxels, medium.Anisotropy,
      [](double v)
      { return v > -1.0 && v < 1.0 ? std::string() : std::string("must be in (-1, 1)"); },
      [](double v) { return static_cast<float>(v); });
  }
  if (problem.empty())
  {
    problem = medium.Validate();
  }
  return problem;
}

vtkDataSetAttributes* vtkGlobalCubeVoxelAttributes(
  vtkImageData* image, const vtkGlobalCubeInputLayout& layout)
{
  if (layout.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return image->GetPointData();
  }
  return image->GetCellData();
}

template <typename T>
void vtkGlobalCubeAddVoxelArray(
  vtkDataSetAttributes* attributes, const char* name, const std::vector<T>& values, int components)
{
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
  std::transform(values.begin(), values.end(), array->GetPointer(0),
    [](T value) { return static_cast<float>(value); });
  attributes->AddArray(array);
}

template void vtkGlobalCubeAddVoxelArray<float>(
  vtkDataSetAttributes*, const char*, const std::vector<float>&, int);
template void vtkGlobalCubeAddVoxelArray<double>(
  vtkDataSetAttributes*, const char*, const std::vector<double>&, int);
template void vtkGlobalCubeAddVoxelArray<std::uint8_t>(
  vtkDataSetAttributes*, const char*, const std::vector<std::uint8_t>&, int);
