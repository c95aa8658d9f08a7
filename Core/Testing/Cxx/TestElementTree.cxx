// SPDX-License-Identifier: BSD-3-Clause
// The element tree of the hierarchy (paper §4, docs/method.md §7c): its levels halve the grid
// rounding up on any extent, its leaves partition the voxels however it is refined, children start
// from their parent without changing the light leaving it (eq. 33), and the levels show the
// leaves' values averaged over split cells and repeated in covered ones.
#include "ElementTree.h"
#include "ElementTreeTestHelpers.h"
#include "FlatSolver.h"
#include "HaarPyramid.h"
#include "MediumHierarchy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace globalcube;

namespace
{
const std::array<int, 3> OddExtent = { 5, 6, 7 };

/// Splits every leaf above the voxels with probability @p probability, the top level's always.
void SplitAtRandom(ElementTree& tree, std::mt19937& generator, double probability)
{
  std::bernoulli_distribution split(probability);
  const int top = tree.GetTopLevel();
  for (int m = top; m >= 1; --m)
  {
    const std::vector<std::size_t> leaves = tree.GetLevel(m).Leaves;
    for (std::size_t cell : leaves)
    {
      if (m == top || split(generator))
      {
        tree.SplitLeaf(m, cell, 1);
      }
    }
  }
  tree.CollectLeaves();
}

/// Every voxel lies in exactly one leaf, in split cells above it and in covered cells below it;
/// the leaf lists hold exactly the leaves, ascending and numbered on across the levels.
void ExpectLeavesPartitionTheVoxels(const ElementTree& tree)
{
  std::size_t leaves = 0;
  for (int m = 0; m <= tree.GetTopLevel(); ++m)
  {
    const ElementLevel& level = tree.GetLevel(m);
    EXPECT_EQ(level.FirstLeaf, leaves) << "level " << m;
    std::vector<std::size_t> expected;
    for (std::size_t cell = 0; cell < level.State.size(); ++cell)
    {
      if (level.State[cell] == ElementState::Leaf)
      {
        expected.push_back(cell);
      }
    }
    EXPECT_EQ(level.Leaves, expected) << "level " << m;
    leaves += level.Leaves.size();
  }
  EXPECT_EQ(tree.GetNumberOfLeaves(), leaves);
  const std::array<int, 3>& extent = tree.GetLevel(0).TheMedium.GetExtent();
  for (int k = 0; k < extent[2]; ++k)
  {
    for (int j = 0; j < extent[1]; ++j)
    {
      for (int i = 0; i < extent[0]; ++i)
      {
        int leafLevel = -1;
        for (int m = tree.GetTopLevel(); m >= 0; --m)
        {
          const ElementState state =
            tree.GetLevel(m).State[test::CellOf(tree.GetMedia(), m, { i, j, k })];
          const ElementState expected = leafLevel < 0
            ? (state == ElementState::Leaf ? ElementState::Leaf : ElementState::Split)
            : ElementState::Covered;
          ASSERT_EQ(state, expected) << "voxel " << i << " " << j << " " << k << ", level " << m;
          leafLevel = state == ElementState::Leaf ? m : leafLevel;
        }
        ASSERT_GE(leafLevel, 0) << "voxel " << i << " " << j << " " << k;
      }
    }
  }
}
} // namespace

TEST(ElementTree, LevelsHalveTheGridRoundingUpAndEveryCellHasOneParent)
{
  for (const std::array<int, 3>& extent :
    { OddExtent, std::array<int, 3>{ 16, 16, 16 }, std::array<int, 3>{ 1, 9, 3 } })
  {
    const Medium medium = test::RandomMedium(extent, 1, 1);
    const int levels = HaarPyramid::GetMaximumLevels(extent);
    const MediumHierarchy media(medium, levels);
    const ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
    ASSERT_EQ(tree.GetTopLevel(), levels);
    for (int m = 0; m <= levels; ++m)
    {
      const HierarchyLevel level = tree.Describe(m);
      for (int a = 0; a < 3; ++a)
      {
        EXPECT_EQ(level.Extent[a], (extent[a] + (1 << m) - 1) >> m) << "level " << m;
        // The same box at every level: the vacuum boundary stays where it is.
        EXPECT_DOUBLE_EQ(level.Extent[a] * level.Spacing[a], extent[a] * medium.GetSpacing()[a]);
      }
      EXPECT_EQ(level.IsLeaf, std::vector<std::uint8_t>(level.IsLeaf.size(), m == levels));
    }
    EXPECT_EQ(tree.Describe(levels).Extent, (std::array<int, 3>{ 1, 1, 1 }));

    for (int m = 1; m <= levels; ++m)
    {
      const std::array<int, 3>& fine = tree.GetLevel(m - 1).TheMedium.GetExtent();
      std::vector<int> parents(tree.GetLevel(m - 1).State.size(), 0);
      for (std::size_t cell = 0; cell < tree.GetLevel(m).State.size(); ++cell)
      {
        const std::array<int, 3> ijk = tree.GetCoordinates(m, cell);
        tree.ForEachChild(m, cell,
          [&](std::size_t child, unsigned onParent)
          {
            ++parents[child];
            const std::array<int, 3> childIjk = tree.GetCoordinates(m - 1, child);
            EXPECT_EQ(MediumHierarchy::Parent(childIjk), ijk);
            for (int a = 0; a < 3; ++a)
            {
              const bool low = childIjk[a] % 2 == 0;
              const bool alone = 2 * ijk[a] + 1 >= fine[a];
              EXPECT_EQ((onParent >> (2 * a)) & 1u, low ? 1u : 0u) << "- face, axis " << a;
              EXPECT_EQ((onParent >> (2 * a + 1)) & 1u, !low || alone ? 1u : 0u)
                << "+ face, axis " << a;
            }
          });
      }
      EXPECT_EQ(parents, std::vector<int>(parents.size(), 1)) << "level " << m - 1;
    }
  }
}

TEST(ElementTree, TheLeavesPartitionTheVoxels)
{
  const Medium medium = test::RandomMedium(OddExtent, 1, 2);
  const MediumHierarchy media(medium, HaarPyramid::GetMaximumLevels(OddExtent));
  ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
  ExpectLeavesPartitionTheVoxels(tree);
  EXPECT_EQ(tree.GetNumberOfLeaves(), 1u);
  std::mt19937 generator(3);
  for (int round = 0; round < tree.GetTopLevel(); ++round)
  {
    SplitAtRandom(tree, generator, 0.5);
    ExpectLeavesPartitionTheVoxels(tree);
  }
  // Leaves on every level but the top: the refinement was not all or nothing.
  for (int m = 0; m < tree.GetTopLevel(); ++m)
  {
    EXPECT_GT(tree.GetLevel(m).Leaves.size(), 0u) << "level " << m;
  }
  EXPECT_LT(tree.GetLevel(0).Leaves.size(), medium.GetNumberOfVoxels());
}

TEST(ElementTree, ChildrenStartFromTheirParentAndKeepTheLightLeavingIt)
{
  const int channels = 3;
  const Medium medium = test::RandomMedium(OddExtent, channels, 4);
  const MediumHierarchy media(medium, 2);
  std::vector<std::vector<float>> emission = test::UniformLevelFaces(media, 0.0f);
  std::mt19937 generator(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (std::vector<float>& level : emission)
  {
    for (float& value : level)
    {
      value = unit(generator);
    }
  }
  ElementTree tree(media, emission);
  for (float& value : tree.GetLevel(2).Radiosity)
  {
    value = unit(generator);
  }
  tree.UnpackLeafFaces(test::RandomLeafFaces(tree, 6));

  for (int m = 2; m >= 1; --m)
  {
    const ElementLevel& parents = tree.GetLevel(m);
    const ElementLevel& children = tree.GetLevel(m - 1);
    const std::vector<float> parentFaces = parents.Faces;
    const std::vector<float> parentRadiosity = parents.Radiosity;
    const std::array<double, 3>& h = children.TheMedium.GetSpacing();
    const double edge = std::min({ h[0], h[1], h[2] });
    for (std::size_t cell : std::vector<std::size_t>(parents.Leaves))
    {
      tree.SplitLeaf(m, cell, 1);
      tree.ForEachChild(m, cell,
        [&](std::size_t child, unsigned onParent)
        {
          ASSERT_EQ(children.State[child], ElementState::Leaf);
          for (int f = 0; f < FaceCount; ++f)
          {
            for (int c = 0; c < channels; ++c)
            {
              const float parent = parentFaces[(cell * FaceCount + f) * channels + c];
              const std::size_t n = (child * FaceCount + f) * channels + c;
              if (onParent & (1u << f))
              {
                EXPECT_EQ(children.Faces[n], parent);
              }
              else
              {
                // Between siblings: the child's emission over the parent's light.
                const float alpha = static_cast<float>(
                  1.0 - std::exp(-children.TheMedium.Extinction[child * channels + c] * edge));
                EXPECT_FLOAT_EQ(
                  children.Faces[n], alpha * emission[m - 1][n] + (1.0f - alpha) * parent);
              }
            }
          }
        });
    }
    tree.CollectLeaves();
    tree.Synchronise();
    // Averaged back from the children on each side, every face of the parents is what it was:
    // the light leaving them is unchanged, and no energy is added.
    EXPECT_EQ(parents.Faces, parentFaces) << "level " << m;
    EXPECT_EQ(parents.Radiosity, parentRadiosity) << "level " << m;
  }
  EXPECT_EQ(tree.GetNumberOfLeaves(), medium.GetNumberOfVoxels());
}

TEST(ElementTree, LevelsShowTheLeavesAveragedOverSplitCellsAndRepeatedInCoveredOnes)
{
  const int channels = 2;
  const Medium medium = test::RandomMedium(OddExtent, channels, 7);
  const MediumHierarchy media(medium, HaarPyramid::GetMaximumLevels(OddExtent));
  ElementTree tree(media, test::UniformLevelFaces(media, 0.0f));
  std::mt19937 generator(8);
  for (int round = 0; round < tree.GetTopLevel(); ++round)
  {
    SplitAtRandom(tree, generator, 0.5);
  }
  const std::vector<float> packed = test::RandomLeafFaces(tree, 9);
  tree.UnpackLeafFaces(packed);
  EXPECT_EQ(
    tree.PackLeaves([&](int m) -> const std::vector<float>& { return tree.GetLevel(m).Faces; }),
    packed);

  const std::size_t width = FaceCount * channels;
  std::size_t split = 0;
  std::size_t covered = 0;
  for (int m = 0; m <= tree.GetTopLevel(); ++m)
  {
    const ElementLevel& level = tree.GetLevel(m);
    for (std::size_t cell = 0; cell < level.State.size(); ++cell)
    {
      if (level.State[cell] == ElementState::Split)
      {
        ++split;
        double sum[FaceCount * 3] = {};
        int count[FaceCount] = {};
        tree.ForEachChild(m, cell,
          [&](std::size_t child, unsigned onParent)
          {
            for (int f = 0; f < FaceCount; ++f)
            {
              if (!(onParent & (1u << f)))
              {
                continue;
              }
              ++count[f];
              for (int c = 0; c < channels; ++c)
              {
                sum[f * channels + c] +=
                  tree.GetLevel(m - 1).Faces[child * width + f * channels + c];
              }
            }
          });
        for (int n = 0; n < FaceCount * channels; ++n)
        {
          ASSERT_GT(count[n / channels], 0);
          EXPECT_FLOAT_EQ(level.Faces[cell * width + n], sum[n] / count[n / channels]);
        }
      }
      else if (level.State[cell] == ElementState::Covered)
      {
        ++covered;
        ASSERT_LT(m, tree.GetTopLevel()) << "the top level covers nothing";
        const std::array<int, 3> parent = MediumHierarchy::Parent(tree.GetCoordinates(m, cell));
        const ElementLevel& coarser = tree.GetLevel(m + 1);
        const std::size_t above = coarser.TheMedium.Index(parent[0], parent[1], parent[2]);
        ASSERT_NE(coarser.State[above], ElementState::Split);
        for (std::size_t n = 0; n < width; ++n)
        {
          EXPECT_EQ(level.Faces[cell * width + n], coarser.Faces[above * width + n]);
        }
      }
    }
  }
  EXPECT_GT(split, 0u);
  EXPECT_GT(covered, 0u);
}
