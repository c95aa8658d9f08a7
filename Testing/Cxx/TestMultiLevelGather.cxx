// SPDX-License-Identifier: BSD-3-Clause
// The multi-level gather (GatherPyramid.h) in whole solves on the CPU backend: the energy balance,
// the walls it must not leak through, the hierarchy on it.
#include "TestHelpers.h"

#include "HierarchicalSolver.h"
#include "SceneLibrary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using namespace globalcube;
using namespace globalcube::test;

SolverSettings MultiLevel(int frameBufferSize, int levels, double footprint)
{
  SolverSettings settings;
  settings.FrameBufferSize = frameBufferSize;
  settings.ConvergenceTolerance = 1e-5;
  settings.GatherLevels = levels;
  settings.GatherFootprint = footprint;
  return settings;
}

SolverResult SolveFlat(const Medium& medium, const SolverSettings& settings)
{
  SolverResult result;
  EXPECT_TRUE(FlatSolver(medium, settings).Solve(result));
  return result;
}

TEST(MultiLevelGather, ConservesEnergyFlatAndHierarchical)
{
  const Medium haze = ToMedium(SceneLibrary::Make("haze-block", 16));
  SolverSettings settings = MultiLevel(8, 4, 4.0);
  const SolverResult flat = SolveFlat(haze, settings);
  EXPECT_TRUE(flat.Converged);
  EXPECT_LT(EnergyImbalance(flat), 1e-5);
  // The coarse rays take fewer steps than the voxels' rays.
  SolverResult single = SolveFlat(haze, MultiLevel(8, 1, 4.0));
  EXPECT_LT(flat.Steps.back().VoxelSteps, 0.8 * single.Steps.back().VoxelSteps);

  // The hierarchy's final gathers balance as far as they are from the flat fixed point
  // (TestHierarchicalSolver).
  settings.HierarchyLevels = 1;
  SolverResult hierarchical;
  ASSERT_TRUE(HierarchicalSolver(haze, settings).Solve(hierarchical));
  EXPECT_LT(EnergyImbalance(hierarchical), 1e-3);
}

TEST(MultiLevelGather, NothingLeavesAClosedOpaqueBox)
{
  // Haze everywhere; an opaque shell one voxel thick from voxel 4 to 13 with a light inside.
  constexpr int N = 18;
  Medium medium({ N, N, N }, { 1.0, 1.0, 1.0 }, 1);
  for (int k = 0; k < N; ++k)
  {
    for (int j = 0; j < N; ++j)
    {
      for (int i = 0; i < N; ++i)
      {
        const std::size_t v = medium.Index(i, j, k);
        const auto in = [&](int low, int high)
        { return i >= low && i <= high && j >= low && j <= high && k >= low && k <= high; };
        medium.Albedo[v] = 0.5f;
        medium.Extinction[v] = 0.1f;
        if (in(4, 13) && !in(5, 12))
        {
          medium.Extinction[v] = std::numeric_limits<float>::infinity();
        }
        else if (in(8, 9))
        {
          medium.Emission[v] = 1.0f;
        }
      }
    }
  }
  // A near field of two voxels: the shell is seen through coarse cells from most receivers. The
  // global cube gathers the light, or the scattered light where rays aimed at the emitters bring
  // the direct light (they meet the shell's edges and corners exactly).
  for (const DirectLighting direct : { DirectLighting::Off, DirectLighting::On })
  {
    SCOPED_TRACE(direct == DirectLighting::On ? "direct light" : "global cube");
    SolverSettings settings = MultiLevel(8, 5, 8.0);
    settings.DirectLight = direct;
    const SolverResult result = SolveFlat(medium, settings);
    EXPECT_LT(EnergyImbalance(result), 1e-5);
    EXPECT_EQ(result.EscapedPower[0], 0.0);
    double outside = 0.0;
    double inside = 0.0;
    for (int k = 0; k < N; ++k)
    {
      for (int j = 0; j < N; ++j)
      {
        for (int i = 0; i < N; ++i)
        {
          const bool out = std::min({ i, j, k }) < 4 || std::max({ i, j, k }) > 13;
          (out ? outside : inside) += result.IncidentRadiation[medium.Index(i, j, k)];
        }
      }
    }
    EXPECT_GT(inside, 0.0);
    EXPECT_EQ(outside, 0.0);
  }
}

TEST(MultiLevelGather, LeaksNoMoreThroughAWallThanTheVoxelsGather)
{
  // The wall scene: a light left of a one-voxel opaque wall; the right half sees light only
  // around the wall's edges, which it does not have (it spans the grid): G there is 0.
  const Medium wall = ToMedium(SceneLibrary::Make("wall", 16));
  const SolverResult single = SolveFlat(wall, MultiLevel(8, 1, 4.0));
  const SolverResult multi = SolveFlat(wall, MultiLevel(8, 5, 8.0));
  EXPECT_LT(EnergyImbalance(multi), 1e-5);
  const double darkSingle = BoxMean(wall, single.IncidentRadiation, { 0.55, 1, 0, 1, 0, 1 });
  const double darkMulti = BoxMean(wall, multi.IncidentRadiation, { 0.55, 1, 0, 1, 0, 1 });
  const double lit = BoxMean(wall, single.IncidentRadiation, { 0, 0.45, 0, 1, 0, 1 });
  EXPECT_GT(lit, 0.0);
  EXPECT_LE(darkMulti, darkSingle + 1e-6 * lit);
  // The lit half agrees with the voxels' gather.
  const double litMulti = BoxMean(wall, multi.IncidentRadiation, { 0, 0.45, 0, 1, 0, 1 });
  EXPECT_NEAR(litMulti, lit, 0.03 * lit);
}

} // namespace
