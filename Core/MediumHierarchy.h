// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MediumHierarchy.h
 * The medium at every level of the hierarchy (paper eq. 27; docs/method.md §7c) and what the
 * static oracle needs: the non-standard Haar decomposition (HaarPyramid) of the opacity, the
 * emission and the opacity-weighted emission, albedo and anisotropy, computed once per run.
 *
 * How a cell of level m is averaged from its voxels: its opacity alpha (per fine voxel edge) is
 * the mean of theirs, so that a ray through the cell's block sees their mean transmittance; the
 * paper's choice too, which makes coarse walls leak (an opaque half-cell is half transparent)
 * rather than thicken (averaging extinction makes a cell with one opaque voxel opaque, and
 * +infinity does not average). Emission, albedo and anisotropy are weighted by what the voxels
 * show or collide: e by alpha, a by alpha, g by alpha a.
 *
 * Level m has ceil(n / 2^m) cells per axis spanning the same box as the voxels (its spacing is
 * the box edge over the cell count, so a far-boundary cell that covers fewer voxels is slightly
 * smaller than 2^m voxels: the vacuum boundary stays where it is).
 */
#ifndef globalcube_MediumHierarchy_h
#define globalcube_MediumHierarchy_h

#include "Medium.h"

#include <array>
#include <vector>

namespace globalcube
{

class MediumHierarchy
{
public:
  /// Decompose @p fine up to @p levels levels (0 <= levels <= HaarPyramid::GetMaximumLevels).
  MediumHierarchy(const Medium& fine, int levels);

  int GetNumberOfLevels() const { return static_cast<int>(this->Media.size()) - 1; }
  /// The medium of level @p level (level 0: a copy of the fine medium).
  const Medium& GetMedium(int level) const { return this->Media[level]; }

  /**
   * The static oracle's measures of cell @p cell at level @p level >= 1: the largest magnitude
   * of a detail coefficient of the opacity (alpha, in [0, 1]) and of the emission (relative to the
   * largest emission of the medium) over every level <= @p level inside the cell's support, every
   * detail type and channel. 0 at level 0.
   */
  float GetOpacityDetail(int level, std::size_t cell) const
  {
    return this->OpacityDetail[level][cell];
  }
  float GetEmissionDetail(int level, std::size_t cell) const
  {
    return this->EmissionDetail[level][cell];
  }

  /// The cell of level @p level - 1 at (i, j, k) of that level lies in cell (i, j, k) / 2.
  static std::array<int, 3> Parent(const std::array<int, 3>& child)
  {
    return { child[0] / 2, child[1] / 2, child[2] / 2 };
  }

private:
  std::vector<Medium> Media;
  std::vector<std::vector<float>> OpacityDetail;
  std::vector<std::vector<float>> EmissionDetail;
};

} // namespace globalcube

#endif
