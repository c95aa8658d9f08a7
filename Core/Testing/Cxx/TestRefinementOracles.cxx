// SPDX-License-Identifier: BSD-3-Clause
// The oracles of the hierarchy (paper §4, docs/method.md §7c): the static one refines exactly the
// cells whose support holds a detail above the threshold and cascades to the stage in one pass,
// the dynamic one refines leaves whose faces differ by more than the threshold times the range of
// the light (among themselves or from their neighbours'), a level per pass, and thresholds of 0
// refine every cell where anything varies.
#include "ElementTree.h"
#include "ElementTreeTestHelpers.h"
#include "FlatSolver.h"
#include "MediumHierarchy.h"
#include "RefinementOracles.h"

#include <gtest/gtest.h>

#include <limits>

using namespace globalcube;

namespace
{
const double Never = std::numeric_limits<double>::infinity();

/// A vacuum of @p extent with one voxel at @p voxel of opacity 0.8 across it, emitting @p source.
Medium OneVoxelInVacuum(
  const std::array<int, 3>& extent, const std::array<int, 3>& voxel, float source)
{
  Medium medium(extent, { 1.0, 1.0, 1.0 }, 1);
  const std::size_t n = medium.Index(voxel[0], voxel[1], voxel[2]);
  medium.Extinction[n] = Medium::ExtinctionFromOpacity(0.8, 1.0);
  medium.Emission[n] = source;
  return medium;
}

/// The leaves of @p tree, top level 1 on a 4 x 4 x 4 grid, that @p oracle selects.
std::vector<std::size_t> Selected(const DynamicOracle& oracle, const ElementTree& tree)
{
  std::vector<std::size_t> selected;
  for (std::size_t cell : tree.GetLevel(1).Leaves)
  {
    if (oracle.Selects(1, cell))
    {
      selected.push_back(cell);
    }
  }
  return selected;
}

/// Faces @p value for the eight top leaves of a 4 x 4 x 4 grid, packed.
std::vector<float> UniformTopFaces(float value)
{
  return std::vector<float>(8 * FaceCount, value);
}

const std::array<int, 3> SmallExtent = { 4, 4, 4 };
const std::array<int, 3> OddExtent = { 6, 5, 7 };
} // namespace

TEST(StaticOracle, RefinesWhereADetailExceedsTheThresholdAndNowhereElse)
{
  const std::array<int, 3> voxel = { 3, 1, 4 };
  const MediumHierarchy unitSource(OneVoxelInVacuum(OddExtent, voxel, 1.0f), 2);
  // The opacity detail of a voxel that does not emit, then the emission detail of one that does:
  // relative to the largest emission, so that the thresholds for a unit source select the same
  // cells a thousand times brighter.
  for (const float source : { 0.0f, 1.0f, 1000.0f })
  {
    const MediumHierarchy media(OneVoxelInVacuum(OddExtent, voxel, source), 2);
    const auto detail = [&](const MediumHierarchy& of, int m)
    {
      const std::size_t cell = test::CellOf(of, m, voxel);
      return source > 0.0f ? of.GetEmissionDetail(m, cell) : of.GetOpacityDetail(m, cell);
    };
    const MediumHierarchy& scale = source > 0.0f ? unitSource : media;
    const float smallest = std::min(detail(scale, 1), detail(scale, 2));
    const float largest = std::max(detail(media, 1), detail(media, 2));
    ASSERT_GT(smallest, 0.0f);
    // The emission's oracle alone where the voxel emits: the opacity threshold is never passed.
    const StaticOracle below = source > 0.0f ? StaticOracle(media, 0.5 * smallest, Never)
                                             : StaticOracle(media, 0.0, 0.5 * smallest);
    const StaticOracle atLargest =
      source > 0.0f ? StaticOracle(media, largest, Never) : StaticOracle(media, 0.0, largest);
    for (int m = 1; m <= 2; ++m)
    {
      for (std::size_t cell = 0; cell < media.GetMedium(m).GetNumberOfVoxels(); ++cell)
      {
        const bool holdsTheVoxel = cell == test::CellOf(media, m, voxel);
        EXPECT_EQ(below.Selects(m, cell), holdsTheVoxel) << "level " << m << ", cell " << cell;
        EXPECT_FALSE(atLargest.Selects(m, cell)) << "level " << m << ", cell " << cell;
      }
    }
  }
}

TEST(StaticOracle, CascadesDownToTheStageInOnePass)
{
  const std::array<int, 3> voxel = { 3, 1, 4 };
  const MediumHierarchy media(OneVoxelInVacuum(OddExtent, voxel, 0.0f), 2);
  const StaticOracle oracle(media, 0.0, 0.0);
  {
    // Stage 1: only the top cell holding the voxel splits.
    ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
    EXPECT_EQ(RefineLeaves(tree, 1, oracle, 0.0), 1u);
    EXPECT_EQ(tree.GetLevel(2).State[test::CellOf(media, 2, voxel)], ElementState::Split);
    EXPECT_EQ(tree.GetLevel(1).State[test::CellOf(media, 1, voxel)], ElementState::Leaf);
    EXPECT_TRUE(tree.GetLevel(0).Leaves.empty());
    // Stage 0 then splits its child.
    EXPECT_EQ(RefineLeaves(tree, 0, oracle, 0.0), 1u);
    EXPECT_EQ(tree.GetLevel(0).State[test::CellOf(media, 0, voxel)], ElementState::Leaf);
    EXPECT_EQ(RefineLeaves(tree, 0, oracle, 0.0), 0u);
  }
  // Stage 0 at once: the voxel is a leaf after one pass, every cell holding it split by the
  // static oracle and no other.
  ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
  EXPECT_EQ(RefineLeaves(tree, 0, oracle, 0.0), 2u);
  EXPECT_EQ(tree.GetLevel(0).State[test::CellOf(media, 0, voxel)], ElementState::Leaf);
  for (int m = 1; m <= 2; ++m)
  {
    const HierarchyLevel level = tree.Describe(m);
    for (std::size_t cell = 0; cell < level.RefinedBy.size(); ++cell)
    {
      EXPECT_EQ(
        level.RefinedBy[cell], cell == test::CellOf(media, m, voxel) ? StaticOracle::Flag : 0)
        << "level " << m << ", cell " << cell;
    }
  }
}

TEST(DynamicOracle, RefinesWhereFacesDifferByMoreThanTheThresholdTimesTheRange)
{
  // Eight top leaves (cell i + 2 (j + 2 k)) in vacuum, every face 1 but one of leaf 0.
  const MediumHierarchy media(Medium(SmallExtent, { 1.0, 1.0, 1.0 }, 1), 1);
  ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
  for (const float scale : { 1.0f, 1000.0f })
  {
    // Its -x face, on the boundary: the leaf's own faces spread by the range, 0.5.
    std::vector<float> faces = UniformTopFaces(scale);
    faces[0 * FaceCount + 0] = 1.5f * scale;
    tree.UnpackLeafFaces(faces);
    EXPECT_DOUBLE_EQ(DynamicOracle(tree, 0.9).GetRange()[0], 0.5 * scale);
    EXPECT_EQ(Selected(DynamicOracle(tree, 0.9), tree), std::vector<std::size_t>{ 0 });
    EXPECT_TRUE(Selected(DynamicOracle(tree, 1.0), tree).empty()) << "the spread is the range";

    // Its +x face, towards leaf 1: that one's -x face differs from it by the range too.
    faces = UniformTopFaces(scale);
    faces[0 * FaceCount + 1] = 1.5f * scale;
    tree.UnpackLeafFaces(faces);
    EXPECT_EQ(Selected(DynamicOracle(tree, 0.9), tree), (std::vector<std::size_t>{ 0, 1 }));
    EXPECT_TRUE(Selected(DynamicOracle(tree, 1.0), tree).empty());
  }
}

TEST(DynamicOracle, RefinesAnIsotropicLeafWhereItsLightJumpsFromTheNeighbours)
{
  // Leaf 0 uniformly twice as bright as the rest: no leaf's own faces spread, but the faces of
  // leaf 0 and of its neighbours along x, y and z (leaves 1, 2, 4) differ across their contact.
  const MediumHierarchy media(Medium(SmallExtent, { 1.0, 1.0, 1.0 }, 1), 1);
  ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
  std::vector<float> faces = UniformTopFaces(1.0f);
  std::fill_n(faces.begin(), FaceCount, 2.0f);
  tree.UnpackLeafFaces(faces);
  EXPECT_EQ(Selected(DynamicOracle(tree, 0.5), tree), (std::vector<std::size_t>{ 0, 1, 2, 4 }));
}

TEST(DynamicOracle, TheRangeLeavesOutTheLeavesThatEmit)
{
  // Top leaf 7 (the voxels 2..3 along every axis) emits, with faces far above the others'.
  Medium medium(SmallExtent, { 1.0, 1.0, 1.0 }, 1);
  for (int k = 2; k < 4; ++k)
  {
    for (int j = 2; j < 4; ++j)
    {
      for (int i = 2; i < 4; ++i)
      {
        medium.Extinction[medium.Index(i, j, k)] = Medium::ExtinctionFromOpacity(0.5, 1.0);
        medium.Emission[medium.Index(i, j, k)] = 1.0f;
      }
    }
  }
  std::vector<float> faces = UniformTopFaces(1.0f);
  faces[0] = 1.5f;
  std::fill_n(faces.begin() + 7 * FaceCount, FaceCount, 100.0f);
  {
    const MediumHierarchy media(medium, 1);
    ASSERT_GT(media.GetMedium(1).Emission[7], 0.0f);
    ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
    tree.UnpackLeafFaces(faces);
    EXPECT_DOUBLE_EQ(DynamicOracle(tree, 0.1).GetRange()[0], 0.5);
  }
  // Where every leaf emits, the range is that of all of them.
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), medium.Extinction[63]);
  std::fill(medium.Emission.begin(), medium.Emission.end(), 1.0f);
  const MediumHierarchy media(medium, 1);
  ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
  tree.UnpackLeafFaces(faces);
  EXPECT_DOUBLE_EQ(DynamicOracle(tree, 0.1).GetRange()[0], 99.0);
}

TEST(RefinementOracles, ZeroThresholdsRefineEveryCellWhereAnythingVaries)
{
  // The medium varies everywhere: the static oracle splits every cell, down to the voxels in one
  // pass.
  {
    const MediumHierarchy media(test::RandomMedium(OddExtent, 3, 1), 2);
    const StaticOracle oracle(media, 0.0, 0.0);
    ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
    const std::size_t above =
      media.GetMedium(1).GetNumberOfVoxels() + media.GetMedium(2).GetNumberOfVoxels();
    EXPECT_EQ(RefineLeaves(tree, 0, oracle, 0.0), above);
    EXPECT_EQ(tree.GetNumberOfLeaves(), media.GetMedium(0).GetNumberOfVoxels());
    EXPECT_EQ(tree.GetLevel(0).Leaves.size(), tree.GetNumberOfLeaves());
  }
  // A vacuum, nothing to refine for the static oracle; the light varies everywhere: the dynamic
  // oracle splits every leaf, a level per pass.
  const MediumHierarchy media(Medium(OddExtent, { 1.0, 1.0, 1.0 }, 3), 2);
  const StaticOracle oracle(media, 0.0, 0.0);
  for (int m = 1; m <= 2; ++m)
  {
    for (std::size_t cell = 0; cell < media.GetMedium(m).GetNumberOfVoxels(); ++cell)
    {
      ASSERT_FALSE(oracle.Selects(m, cell)) << "level " << m << ", cell " << cell;
    }
  }
  ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
  tree.UnpackLeafFaces(test::RandomLeafFaces(tree, 2));
  for (int m = 2; m >= 1; --m)
  {
    const std::size_t cells = media.GetMedium(m).GetNumberOfVoxels();
    EXPECT_EQ(RefineLeaves(tree, 0, oracle, 0.0), cells) << "level " << m;
    EXPECT_EQ(tree.GetNumberOfLeaves(), media.GetMedium(m - 1).GetNumberOfVoxels());
    EXPECT_EQ(tree.Describe(m).RefinedBy, std::vector<std::uint8_t>(cells, DynamicOracle::Flag));
  }
  EXPECT_EQ(RefineLeaves(tree, 0, oracle, 0.0), 0u);
}
