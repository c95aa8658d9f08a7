// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkGlobalCubeInputConversion.h
 * Voxel arrays in and out of the numerical core: the input image and its selected arrays become a
 * Medium (refusing bad input -- a missing array, a value out of range, NaN or Inf, a bad spacing --
 * with one sentence that names it), per-voxel results become arrays.
 * Shared by the solver filters so that all of them read and write data the same way.
 */
#ifndef vtkGlobalCubeInputConversion_h
#define vtkGlobalCubeInputConversion_h

#include "Medium.h"

#include <array>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSetAttributes;
class vtkImageData;

/// Where the voxels of the input live and what was read from it.
struct vtkGlobalCubeInputLayout
{
  /// vtkDataObject::FIELD_ASSOCIATION_POINTS or _CELLS: one voxel per point or per cell.
  int Association = 0;
  std::array<int, 3> Voxels = { 0, 0, 0 };
  double OpacityUnitDistance = 0.0;
};

/// The selected arrays; Albedo and Anisotropy may be null (absent).
struct vtkGlobalCubeInputArrays
{
  vtkDataArray* Source = nullptr;
  int SourceAssociation = 0;
  vtkDataArray* Opacity = nullptr;
  int OpacityAssociation = 0;
  vtkDataArray* Albedo = nullptr;
  int AlbedoAssociation = 0;
  vtkDataArray* Anisotropy = nullptr;
  int AnisotropyAssociation = 0;
};

/**
 * Fill @p medium from @p image. @p defaultAlbedo is used where there is no Albedo array,
 * @p opacityUnitDistance (0: the mean voxel spacing) converts opacity to extinction.
 * Returns an empty string on success, else the one-sentence error for the user.
 */
std::string vtkGlobalCubeConvertInput(vtkImageData* image, const vtkGlobalCubeInputArrays& arrays,
  double defaultAlbedo, double opacityUnitDistance, globalcube::Medium& medium,
  vtkGlobalCubeInputLayout& layout);

/// The names of the point and cell arrays of @p image, for "array not found" errors.
std::string vtkGlobalCubeListArrays(vtkImageData* image);

/// The point or cell attributes of @p image that hold one value per voxel.
vtkDataSetAttributes* vtkGlobalCubeVoxelAttributes(
  vtkImageData* image, const vtkGlobalCubeInputLayout& layout);

/// Add a float array of @p components per voxel to @p attributes, converted from @p values.
template <typename T>
void vtkGlobalCubeAddVoxelArray(
  vtkDataSetAttributes* attributes, const char* name, const std::vector<T>& values, int components);

#endif
