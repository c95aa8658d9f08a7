// SPDX-License-Identifier: BSD-3-Clause
// The hierarchical global cube (paper §4; docs/method.md §7c): the flat solve is the special case
// of no levels, refinement adds no energy, the leaves cover every voxel once, the answer
// converges to the flat one as the thresholds decrease (Fig. 10), the flat one converges as R
// grows (Fig. 9), and the oracles refine where the paper says (the sofa boundaries, the lit
// regions). GLOBALCUBE_TEST_BACKEND=opengl runs the solves on the OpenGL backend.
#include "ElementTree.h"
#include "HierarchicalSolver.h"
#include "MediumHierarchy.h"
#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace globalcube;

namespace
{
SolverSettings Settings(int frameBufferSize, int levels, double threshold)
{
  SolverSettings settings;
  settings.FrameBufferSize = frameBufferSize;
  settings.ConvergenceTolerance = 1e-5;
  settings.HierarchyLevels = levels;
  settings.EmissionThreshold = threshold;
  settings.OpacityThreshold = threshold;
  settings.RadiosityThreshold = threshold;
  // One final gather: the hierarchy itself must converge, not only the sweeps after it.
  settings.FinalGathers = 1;
  return settings;
}

SolverResult SolveHierarchy(const Medium& medium, const SolverSettings& settings)
{
  SolverResult result;
  EXPECT_TRUE(HierarchicalSolver(medium, settings)
                .Solve(result, FlatSolver::ProgressCallback(), test::TestBackend()));
  return result;
}

/// sqrt(mean (a - b)^2) / sqrt(mean b^2): eq. 35's 2-norm, relative.
double RelativeRms(const std::vector<float>& a, const std::vector<float>& b)
{
  double difference = 0.0;
  double norm = 0.0;
  for (std::size_t n = 0; n < b.size(); ++n)
  {
    difference += (static_cast<double>(a[n]) - b[n]) * (static_cast<double>(a[n]) - b[n]);
    norm += static_cast<double>(b[n]) * b[n];
  }
  return std::sqrt(difference / norm);
}

/// The level whose leaf covers voxel (i, j, k), or -1 when none or several do.
int LeafLevel(const SolverResult& result, int i, int j, int k)
{
  int level = -1;
  for (std::size_t m = 0; m < result.Hierarchy.size(); ++m)
  {
    const HierarchyLevel& cells = result.Hierarchy[m];
    const std::size_t cell =
      (static_cast<std::size_t>(k >> m) * cells.Extent[1] + (j >> m)) * cells.Extent[0] + (i >> m);
    if (cells.IsLeaf[cell])
    {
      if (level >= 0)
      {
        return -1;
      }
      level = static_cast<int>(m);
    }
  }
  return level;
}
} // namespace

TEST(HierarchicalSolver, NoLevelsIsTheFlatSolve)
{
  const Medium medium = ToMedium(SceneLibrary::Make("haze-block", 8));
  const SolverSettings settings = Settings(4, 0, 0.1);
  SolverResult flat;
  ASSERT_TRUE(FlatSolver(medium, settings).Solve(flat, {}, test::TestBackend()));
  const SolverResult hierarchical = SolveHierarchy(medium, settings);
  EXPECT_EQ(hierarchical.Radiosity, flat.Radiosity);
  EXPECT_EQ(hierarchical.Faces, flat.Faces);
  ASSERT_EQ(hierarchical.Hierarchy.size(), 1u);
}

TEST(HierarchicalSolver, ChildrenKeepThePowerLeavingTheirParent)
{
  // A parent of 2 x 2 x 2 children: each child face on the parent's surface has a quarter of its
  // area, so the power leaving through face f is the sum of those children's face f over 4.
  const float parent[FaceCount] = { 0.3f, 1.7f, 0.0f, 2.5f, 0.9f, 0.05f };
  const float emission[FaceCount] = { 0.4f, 0.4f, 0.4f, 0.4f, 0.4f, 0.4f };
  for (float opacity : { 0.0f, 0.3f, 1.0f })
  {
    double leaving[FaceCount] = {};
    for (int offset = 0; offset < 8; ++offset)
    {
      unsigned onParent = 0;
      for (int f = 0; f < FaceCount; ++f)
      {
        const bool high = (offset >> (f / 2)) & 1;
        onParent |= high == (f % 2 == 1) ? 1u << f : 0u;
      }
      float child[FaceCount];
      ChildFaces(parent, emission, &opacity, onParent, 1, child);
      for (int f = 0; f < FaceCount; ++f)
      {
        if (onParent & (1u << f))
        {
          leaving[f] += child[f] / 4.0;
        }
        else
        {
          // Between siblings: the child's own emission over the parent's light.
          EXPECT_FLOAT_EQ(child[f], opacity * emission[f] + (1.0f - opacity) * parent[f]);
        }
      }
    }
    for (int f = 0; f < FaceCount; ++f)
    {
      EXPECT_FLOAT_EQ(static_cast<float>(leaving[f]), parent[f]) << "face " << f;
    }
  }
}

TEST(HierarchicalSolver, TheLeavesCoverEveryVoxelExactlyOnce)
{
  for (const char* name : { "haze-block", "wall" })
  {
    for (int size : { 12, 13 })
    {
      const Medium medium = ToMedium(SceneLibrary::Make(name, size));
      const SolverResult result = SolveHierarchy(medium, Settings(4, 2, 0.05));
      ASSERT_EQ(result.Hierarchy.size(), 3u);
      bool refined = false;
      for (int k = 0; k < size; ++k)
      {
        for (int j = 0; j < size; ++j)
        {
          for (int i = 0; i < size; ++i)
          {
            const int level = LeafLevel(result, i, j, k);
            ASSERT_GE(level, 0) << name << " " << size << ": voxel " << i << " " << j << " " << k;
            refined = refined || level < 2;
          }
        }
      }
      EXPECT_TRUE(refined) << name;
    }
  }
}

TEST(HierarchicalSolver, BalancesEnergyAsItApproachesTheFlatSolve)
{
  // No opaque voxels: the flat solve balances within 1e-3 (TestInvariants). The final gather's
  // balance measures how far the hierarchy's light is from that fixed point: it shrinks as the
  // thresholds do, to the flat solve's level.
  const Medium medium = ToMedium(SceneLibrary::Make("scattering-cube", 12, { { "albedo", 0.7 } }));
  double coarsest = 0.0;
  for (double threshold : { 1.0, 0.1, 0.03 })
  {
    const SolverResult result = SolveHierarchy(medium, Settings(8, 2, threshold));
    ASSERT_TRUE(result.Converged);
    const double imbalance = test::EnergyImbalance(result);
    std::cout << "threshold " << threshold << ": energy imbalance " << imbalance << "\n";
    if (threshold == 1.0)
    {
      coarsest = imbalance;
    }
    else
    {
      EXPECT_LT(imbalance, 1e-3) << "threshold " << threshold;
      EXPECT_LT(imbalance, coarsest) << "threshold " << threshold;
    }
    for (float value : result.Radiosity)
    {
      ASSERT_TRUE(std::isfinite(value));
    }
  }
}

TEST(HierarchicalSolver, ConvergesToTheFlatSolveAsTheThresholdsDecrease)
{
  const Medium medium = ToMedium(SceneLibrary::Make("haze-block", 16));
  SolverResult flat;
  ASSERT_TRUE(FlatSolver(medium, Settings(8, 0, 0.0)).Solve(flat, {}, test::TestBackend()));
  double previous = INFINITY;
  std::size_t previousLeaves = 0;
  for (double threshold : { 0.3, 0.1, 0.03, 0.01, 0.003 })
  {
    const SolverResult result = SolveHierarchy(medium, Settings(8, 2, threshold));
    ASSERT_TRUE(result.Converged) << threshold;
    const double error = RelativeRms(result.Radiosity, flat.Radiosity);
    std::size_t leaves = 0;
    for (std::size_t n = 0; n < result.Hierarchy[0].IsLeaf.size(); ++n)
    {
      leaves += result.Hierarchy[0].IsLeaf[n];
    }
    std::cout << "threshold " << threshold << ": " << leaves << " voxel leaves, RMS difference "
              << error << "\n";
    // Smaller thresholds refine a superset; the error may stay where nothing more was refined.
    EXPECT_GE(leaves, previousLeaves);
    EXPECT_LE(error, previous * (1.0 + 1e-3) + 1e-6) << "threshold " << threshold;
    previous = error;
    previousLeaves = leaves;
  }
  EXPECT_LT(previous, 0.01);
}

TEST(HierarchicalSolver, TheFlatSolveConvergesAsTheFrameBufferGrows)
{
  // The paper's Fig. 9 on a small scene: the error against R = 32 shrinks as R grows. The
  // gather's own convergence: with the direct light (docs/method.md §4c) R = 8 is already within
  // the reference's error.
  const Medium medium = ToMedium(SceneLibrary::Make("haze-block", 10));
  const auto gatherOnly = [](int size)
  {
    SolverSettings settings = Settings(size, 0, 0.0);
    settings.DirectLight = DirectLighting::Off;
    return settings;
  };
  SolverResult reference;
  ASSERT_TRUE(FlatSolver(medium, gatherOnly(32)).Solve(reference, {}, test::TestBackend()));
  double previous = INFINITY;
  for (int size : { 2, 4, 8, 16 })
  {
    SolverResult result;
    ASSERT_TRUE(FlatSolver(medium, gatherOnly(size)).Solve(result, {}, test::TestBackend()));
    const double error = RelativeRms(result.IncidentRadiation, reference.IncidentRadiation);
    std::cout << "R = " << size << ": RMS difference of G to R = 32: " << error << "\n";
    EXPECT_LT(error, previous) << "R = " << size;
    previous = error;
  }
}

TEST(HierarchicalSolver, OraclesRefineTheSofaBoundariesAndTheLitRegions)
{
  const Medium medium = ToMedium(SceneLibrary::Make("lounge", 32));
  const SolverResult result = SolveHierarchy(medium, Settings(4, 2, 0.1));
  const MediumHierarchy media(medium, 2);
  const int channels = medium.GetNumberOfChannels();
  for (int m = 1; m <= 2; ++m)
  {
    const HierarchyLevel& cells = result.Hierarchy[m];
    const Medium& level = media.GetMedium(m);
    std::size_t statically = 0;
    std::size_t onBoundaries = 0;
    double litDynamic = 0.0;
    std::size_t dynamic = 0;
    double litLeaves = 0.0;
    std::size_t leaves = 0;
    for (std::size_t cell = 0; cell < cells.RefinedBy.size(); ++cell)
    {
      if (cells.RefinedBy[cell] & 1)
      {
        ++statically;
        // A boundary: the cell averages opaque and clear voxels, or emits.
        const float opacity = static_cast<float>(
          -std::expm1(-level.Extinction[cell * channels] * medium.GetSpacing()[0]));
        onBoundaries += (opacity > 0.05f && opacity < 0.99f) || level.Emission[cell * channels] > 0;
      }
      if (cells.RefinedBy[cell] == 2)
      {
        litDynamic += cells.Radiosity[cell * channels];
        ++dynamic;
      }
      if (cells.IsLeaf[cell] && level.Emission[cell * channels] == 0.0f)
      {
        litLeaves += cells.Radiosity[cell * channels];
        ++leaves;
      }
    }
    std::cout << "level " << m << ": " << statically << " cells refined statically ("
              << onBoundaries << " on boundaries), " << dynamic << " dynamically (mean radiosity "
              << litDynamic / std::max<std::size_t>(dynamic, 1) << " against "
              << litLeaves / std::max<std::size_t>(leaves, 1) << " of the leaves)\n";
    EXPECT_GT(statically, 0u);
    EXPECT_GE(onBoundaries, statically * 9 / 10);
    if (m == 1)
    {
      ASSERT_GT(dynamic, 0u);
      ASSERT_GT(leaves, 0u);
      EXPECT_GT(litDynamic / dynamic, litLeaves / leaves);
    }
  }
}

TEST(HierarchicalSolver, TheFinalGathersSayWhatTheyChangedAndHowFarTheFlatSolveRemains)
{
  // The main job's settings: what the final gathers change is the share of G the hierarchy's
  // coarse leaves had wrong; the error estimate after them is the distance left to the flat
  // solve's fixed point, in G.
  for (const char* scene : { "lounge", "haze-block" })
  {
    const Medium medium = ToMedium(SceneLibrary::Make(scene, 16));
    SolverSettings settings;
    settings.FrameBufferSize = 8;
    settings.HierarchyLevels = 2;
    settings.RadiosityThreshold = 0.1;
    const SolverResult result = SolveHierarchy(medium, settings);
    settings.HierarchyLevels = 0;
    settings.ConvergenceTolerance = 1e-6;
    SolverResult flat;
    ASSERT_TRUE(FlatSolver(medium, settings).Solve(flat, {}, test::TestBackend()));
    double distance = 0.0;
    double total = 0.0;
    for (std::size_t n = 0; n < flat.IncidentRadiation.size(); ++n)
    {
      distance += std::fabs(result.IncidentRadiation[n] - flat.IncidentRadiation[n]);
      total += flat.IncidentRadiation[n];
    }
    distance /= total;
    const RelaxationStep& last = result.Steps.back();
    std::cout << scene << ": the final gathers changed G by " << result.GatherChange
              << ", the last by " << last.Change << "; estimated error " << result.ErrorEstimate
              << ", distance to the flat solve " << distance << "\n";
    ASSERT_TRUE(result.Converged);
    EXPECT_EQ(last.Type, RelaxationStep::Kind::Gather);
    EXPECT_GT(result.GatherChange, last.Change);
    EXPECT_EQ(result.ErrorEstimate, last.ErrorEstimate);
    EXPECT_GE(result.ErrorEstimate, 0.8 * distance) << scene;
    EXPECT_LE(result.ErrorEstimate, 10.0 * distance) << scene;
  }
}

TEST(HierarchicalSolver, TheConvergenceTablePricesEverySecondOfTheSolve)
{
  // What accuracy costs in time counts the setup: the rows of the tables, of every level's
  // transport balance and direct pass come before the sweeps, in the order they ran, and with
  // the sweeps they make up the solve's wall time but for the effects' analysis around it.
  const Medium medium = ToMedium(SceneLibrary::Make("lounge", 16));
  for (int levels : { 0, 1 })
  {
    SolverSettings settings;
    settings.FrameBufferSize = 4;
    settings.HierarchyLevels = levels;
    const SolverResult result = SolveHierarchy(medium, settings);
    using Kind = RelaxationStep::Kind;
    std::vector<std::pair<Kind, int>> expected = { { Kind::Setup, levels } };
    for (int m = levels; m >= 0; --m)
    {
      expected.push_back({ Kind::Balance, m });
      expected.push_back({ Kind::DirectLight, m });
    }
    ASSERT_EQ(result.Setup.size(), expected.size()) << levels << " levels";
    double seconds = 0.0;
    for (std::size_t r = 0; r < expected.size(); ++r)
    {
      const RelaxationStep& row = result.Setup[r];
      EXPECT_EQ(row.Type, expected[r].first) << "row " << r;
      EXPECT_EQ(row.Level, expected[r].second) << "row " << r;
      EXPECT_EQ(row.Step, 0);
      EXPECT_TRUE(std::isnan(row.MaxUpdate) && std::isnan(row.Change));
      EXPECT_GE(row.Seconds, 0.0);
      seconds += row.Seconds;
    }
    EXPECT_GT(result.Setup[1].Elements, 0u) << "the balance walks the non-empty voxels";
    EXPECT_GT(result.Setup[1].Seconds, 0.0);
    for (const RelaxationStep& step : result.Steps)
    {
      EXPECT_TRUE(
        step.Type == Kind::Jacobi || step.Type == Kind::Krylov || step.Type == Kind::Gather);
      seconds += step.Seconds;
    }
    std::cout << levels << " levels: the table's rows add up to " << seconds << " s of the solve's "
              << result.Seconds << " s\n";
    EXPECT_LE(seconds, result.Seconds);
    EXPECT_GE(seconds, 0.9 * result.Seconds);
  }
}
