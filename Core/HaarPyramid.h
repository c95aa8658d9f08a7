// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HaarPyramid.h
 * The non-standard 3D Haar decomposition of a per-voxel field (paper §2.3; docs/method.md §7c):
 * level m >= 1 holds, per cell of 2^m x 2^m x 2^m voxels, the block average (lowpass) and seven
 * detail coefficients (one per non-empty set of axes along which the cell's two halves differ).
 *
 * Any grid size: level m has ceil(n / 2^m) cells per axis and a cell at the far boundary covers
 * only the voxels that exist. Each 2 x 2 x 2 group is transformed axis by axis with pairs weighted
 * by the voxels their halves cover, (c0, c1) -> (s, d) with s = (w0 c0 + w1 c1) / (w0 + w1) and
 * d = c0 - s (a half that does not exist gives d = 0), so the lowpass is the exact block average
 * of the voxels present and the synthesis c0 = s + d, c1 = s - d w0 / w1 reproduces the input.
 */
#ifndef globalcube_HaarPyramid_h
#define globalcube_HaarPyramid_h

#include <array>
#include <cstddef>
#include <vector>

namespace globalcube
{

class HaarPyramid
{
public:
  /// Detail coefficients per cell: axis sets {x}, {y}, {x,y}, {z}, {x,z}, {y,z}, {x,y,z}
  /// (index = axis bit mask - 1).
  static constexpr int DetailTypes = 7;

  /**
   * Decompose @p values ([voxel * channels + channel], voxel index i + nx (j + ny k)) on
   * @p extent up to @p levels levels (0 <= levels <= GetMaximumLevels(extent)).
   */
  HaarPyramid(
    const std::vector<float>& values, const std::array<int, 3>& extent, int channels, int levels);

  /// Levels until a single cell covers the grid.
  static int GetMaximumLevels(const std::array<int, 3>& extent);

  int GetNumberOfLevels() const { return static_cast<int>(this->Extents.size()) - 1; }
  int GetNumberOfChannels() const { return this->Channels; }
  /// Cells per axis at level @p level (level 0: the voxels).
  const std::array<int, 3>& GetExtent(int level) const { return this->Extents[level]; }
  /// Block averages at level @p level, [cell * channels + channel] (level 0: the input).
  const std::vector<float>& GetLowpass(int level) const { return this->Lowpass[level]; }
  /// Detail coefficients of level @p level >= 1, [(cell * DetailTypes + type) * channels + c].
  const std::vector<float>& GetDetails(int level) const { return this->Details[level]; }
  /// Voxels a cell covers along @p axis: 2^level, fewer at the far boundary.
  int GetCellWidth(int level, int axis, int index) const;

  /// The finest field rebuilt from the coarsest lowpass and every level's details.
  std::vector<float> Synthesize() const;

private:
  struct Group;
  /// Calls @p visit for every 2 x 2 x 2 group of level m - 1 (a cell of level m).
  template <typename Visit>
  void ForEachGroup(int m, Visit&& visit) const;

  int Channels;
  std::array<int, 3> FineExtent;
  std::vector<std::array<int, 3>> Extents;
  std::vector<std::vector<float>> Lowpass;
  std::vector<std::vector<float>> Details; ///< Details[0] is empty
};

} // namespace globalcube

#endif
