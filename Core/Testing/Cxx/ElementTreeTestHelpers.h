// SPDX-License-Identifier: BSD-3-Clause
// Helpers of the tests of the element tree and the refinement oracles: random media, the cells
// that hold a voxel, the emission a tree starts from, random face values of its leaves.
#ifndef globalcube_ElementTreeTestHelpers_h
#define globalcube_ElementTreeTestHelpers_h

#include "ElementTree.h"
#include "Medium.h"
#include "MediumHierarchy.h"

#include <array>
#include <random>
#include <vector>

namespace globalcube
{
namespace test
{

/// A medium of @p extent whose every voxel and channel has a random opacity across a voxel (in
/// [0.05, 0.95]), albedo and Source, and no anisotropy.
inline Medium RandomMedium(const std::array<int, 3>& extent, int channels, unsigned seed)
{
  Medium medium(extent, { 1.0, 1.0, 1.0 }, channels);
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> opacity(0.05, 0.95);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (std::size_t n = 0; n < medium.Extinction.size(); ++n)
  {
    medium.Extinction[n] = Medium::ExtinctionFromOpacity(opacity(generator), 1.0);
    medium.Albedo[n] = unit(generator);
    medium.Emission[n] = unit(generator);
  }
  return medium;
}

/// The index on the grid of level @p level of @p media of the cell that holds voxel @p voxel.
inline std::size_t CellOf(const MediumHierarchy& media, int level, const std::array<int, 3>& voxel)
{
  return media.GetMedium(level).Index(voxel[0] >> level, voxel[1] >> level, voxel[2] >> level);
}

/// Per level of @p media, every face of every cell @p value: the emission a tree starts from.
inline std::vector<std::vector<float>> UniformLevelFaces(const MediumHierarchy& media, float value)
{
  std::vector<std::vector<float>> faces;
  for (int m = 0; m <= media.GetNumberOfLevels(); ++m)
  {
    const Medium& level = media.GetMedium(m);
    faces.emplace_back(level.GetNumberOfVoxels() * FaceCount * level.GetNumberOfChannels(), value);
  }
  return faces;
}

/// Random face values in [0.1, 2] for the leaves of @p tree, packed (ElementTree::PackLeaves).
inline std::vector<float> RandomLeafFaces(const ElementTree& tree, unsigned seed)
{
  std::mt19937 generator(seed);
  std::uniform_real_distribution<float> value(0.1f, 2.0f);
  std::vector<float> faces(tree.GetNumberOfLeaves() * FaceCount * tree.GetNumberOfChannels());
  for (float& face : faces)
  {
    face = value(generator);
  }
  return faces;
}

} // namespace test
} // namespace globalcube

#endif
