// SPDX-License-Identifier: BSD-3-Clause
// Small bright sources without ray effects (the direct light, DirectLight.h), on either backend:
// against the exact uncollided solution in a void and behind a shield, behind and around an opaque
// wall, the energy balance with the direct light, the lounge against a finer cube.
#include "HierarchicalSolver.h"
#include "MonteCarlo.h"
#include "SceneLibrary.h"
#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace globalcube;

namespace
{
/// The extinction of the void, and of the shield's four slabs along x (optical thickness per
/// voxel 0.3 to 1: 2.7 mean free paths).
constexpr float VoidExtinction = 0.05f;
constexpr int ShieldStart = 10;
constexpr float Shield[4] = { 0.3f, 0.6f, 0.8f, 1.0f };

/// A near void of unit voxels whose extinction varies along x only, with a source of radiance 1
/// in the voxels [lower, upper] (which have the void's extinction).
Medium SlabMedium(bool shield, const std::array<int, 3>& lower, const std::array<int, 3>& upper)
{
  Medium medium({ 28, 15, 15 }, { 1.0, 1.0, 1.0 }, 1);
  const std::array<int, 3>& n = medium.GetExtent();
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        const bool inShield = shield && i >= ShieldStart && i < ShieldStart + 4;
        medium.Extinction[medium.Index(i, j, k)] = inShield ? Shield[i - ShieldStart] : VoidExtinction;
        const bool source = i >= lower[0] && i <= upper[0] && j >= lower[1] && j <= upper[1] &&
          k >= lower[2] && k <= upper[2];
        medium.Emission[medium.Index(i, j, k)] = source ? 1.0f : 0.0f;
      }
    }
  }
  return medium;
}

/// The optical depth of the segment from @p a to @p b in a medium whose extinction depends on x
/// alone: the extinction of each unit slab times the segment's length inside it.
double SlabDepth(const Medium& medium, const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  const double length = std::sqrt(
    (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
  const double x0 = std::min(a[0], b[0]);
  const double x1 = std::max(a[0], b[0]);
  const auto sigma = [&](int i) { return static_cast<double>(medium.Extinction[medium.Index(i, 0, 0)]); };
  if (x1 - x0 < 1e-12)
  {
    return sigma(static_cast<int>(std::floor(x0))) * length;
  }
  double depth = 0.0;
  for (int i = static_cast<int>(std::floor(x0)); i <= static_cast<int>(std::floor(x1)); ++i)
  {
    const double inside = std::min<double>(x1, i + 1) - std::max<double>(x0, i);
    depth += sigma(i) * std::max(0.0, inside) / (x1 - x0) * length;
  }
  return depth;
}

/**
 * The exact uncollided G averaged over voxel (i, j, k), as IncidentRadiation is: over 2^3
 * Gauss-Legendre points of the voxel, every source voxel's volume emission sigma e, integrated
 * over 4^3 points of it, times exp(-tau) along the straight line over the squared distance.
 */
double ExactG(const Medium& medium, int i, int j, int k)
{
  const std::array<int, 3>& n = medium.GetExtent();
  constexpr int m = 4;
  const double gauss[2] = { 0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0) };
  double g = 0.0;
  for (int point = 0; point < 8; ++point)
  {
    const std::array<double, 3> p = { i + gauss[point & 1], j + gauss[(point >> 1) & 1],
      k + gauss[(point >> 2) & 1] };
    for (std::size_t q = 0; q < medium.GetNumberOfVoxels(); ++q)
    {
      if (medium.Emission[q] == 0.0f)
      {
        continue;
      }
      const int qi = static_cast<int>(q % n[0]), qj = static_cast<int>((q / n[0]) % n[1]),
                qk = static_cast<int>(q / (n[0] * n[1]));
      const double density = medium.Extinction[q] * medium.Emission[q] / (8 * m * m * m);
      for (int c = 0; c < m; ++c)
      {
        for (int b = 0; b < m; ++b)
        {
          for (int a = 0; a < m; ++a)
          {
            const std::array<double, 3> x = { qi + (a + 0.5) / m, qj + (b + 0.5) / m,
              qk + (c + 0.5) / m };
            const double r2 = (x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) +
              (x[2] - p[2]) * (x[2] - p[2]);
            g += density * std::exp(-SlabDepth(medium, x, p)) / r2;
          }
        }
      }
    }
  }
  return g;
}

/// Whether voxel (i, j, k) is three voxels or more (per axis) from every source voxel.
bool FarFromTheSource(const Medium& medium, int i, int j, int k)
{
  const std::array<int, 3>& n = medium.GetExtent();
  for (int c = std::max(0, k - 2); c <= std::min(n[2] - 1, k + 2); ++c)
  {
    for (int b = std::max(0, j - 2); b <= std::min(n[1] - 1, j + 2); ++b)
    {
      for (int a = std::max(0, i - 2); a <= std::min(n[0] - 1, i + 2); ++a)
      {
        if (medium.Emission[medium.Index(a, b, c)] != 0.0f)
        {
          return false;
        }
      }
    }
  }
  return true;
}

SolverResult SolveWith(const Medium& medium, int frameBufferSize, DirectLighting direct,
  int levels = 0)
{
  SolverSettings settings;
  settings.FrameBufferSize = frameBufferSize;
  settings.ConvergenceTolerance = 1e-5;
  settings.DirectLight = direct;
  settings.HierarchyLevels = levels;
  SolverResult result;
  EXPECT_TRUE(HierarchicalSolver(medium, settings)
                .Solve(result, FlatSolver::ProgressCallback(), test::TestBackend()));
  return result;
}

struct SourceCase
{
  const char* Name;
  bool Block;
  bool Shield;
};

void PrintTo(const SourceCase& c, std::ostream* os)
{
  *os << c.Name;
}

class AgainstTheExactSolution : public ::testing::TestWithParam<SourceCase>
{
};
} // namespace

TEST_P(AgainstTheExactSolution, WithinTwoPercentAtThreeVoxelsAndMoreAtR8)
{
  // A point source (one voxel) or a block of 2^3 voxels in a near void, with or without a shield
  // of 2.7 mean free paths: no scattering, so G is the uncollided light.
  const SourceCase& param = GetParam();
  const std::array<int, 3> lower = { 2, 6, 6 };
  const std::array<int, 3> upper = param.Block ? std::array<int, 3>{ 3, 7, 7 } : lower;
  const Medium medium = SlabMedium(param.Shield, lower, upper);
  const SolverResult result = SolveWith(medium, 8, DirectLighting::Auto);
  ASSERT_TRUE(result.Direct.Ran) << result.Effects;
  const std::array<int, 3>& n = medium.GetExtent();
  std::vector<double> errors;
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        if (!FarFromTheSource(medium, i, j, k))
        {
          continue;
        }
        const double exact = ExactG(medium, i, j, k);
        const double g = result.IncidentRadiation[medium.Index(i, j, k)];
        ASSERT_GT(g, 0.0) << "dark voxel " << i << " " << j << " " << k;
        errors.push_back(std::fabs(g / exact - 1.0));
        EXPECT_LT(errors.back(), 0.02) << i << " " << j << " " << k << ": G " << g << ", exact "
                                       << exact;
      }
    }
  }
  std::sort(errors.begin(), errors.end());
  std::printf("%s: %zu voxels, median error %.4f, largest %.4f\n", param.Name, errors.size(),
    errors[errors.size() / 2], errors.back());
  EXPECT_NEAR(result.AbsorbedPower[0] + result.EscapedPower[0], result.EmittedPower[0],
    1e-3 * result.EmittedPower[0]);
}

INSTANTIATE_TEST_SUITE_P(SmallSources, AgainstTheExactSolution,
  ::testing::Values(SourceCase{ "point source in a void", false, false },
    SourceCase{ "block in a void", true, false }, SourceCase{ "point source behind a shield", false, true },
    SourceCase{ "block behind a shield", true, true }));

TEST(SmallSources, NothingDirectReachesBehindAnOpaqueWall)
{
  // A one-voxel opaque wall across the whole grid between the source and the far side, nothing
  // scattering: G is exactly 0 beyond it.
  Medium medium = SlabMedium(false, { 3, 7, 7 }, { 3, 7, 7 });
  const std::array<int, 3>& n = medium.GetExtent();
  for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
  {
    if (static_cast<int>(v % n[0]) == 8)
    {
      medium.Extinction[v] = INFINITY;
      medium.Albedo[v] = 0.5f;
    }
  }
  const SolverResult result = SolveWith(medium, 8, DirectLighting::On);
  ASSERT_TRUE(result.Direct.Ran);
  for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
  {
    if (static_cast<int>(v % n[0]) > 8)
    {
      ASSERT_EQ(result.IncidentRadiation[v], 0.0f) << "voxel " << v;
    }
  }
  EXPECT_GT(result.IncidentRadiation[medium.Index(7, 7, 7)], 0.0f);
}

TEST(SmallSources, AroundTheEdgeOfAWallAgainstMonteCarlo)
{
  // A point source in scattering haze behind a wall that leaves a gap at the top: the light that
  // reaches the far side goes through the gap or scatters round the edge. G there, with the
  // direct light and without, against a Monte Carlo walk of the same voxels.
  Medium medium({ 16, 16, 16 }, { 1.0, 1.0, 1.0 }, 1);
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), 0.3f);
  std::fill(medium.Albedo.begin(), medium.Albedo.end(), 0.8f);
  for (int k = 0; k < 16; ++k)
  {
    for (int j = 0; j < 11; ++j)
    {
      medium.Extinction[medium.Index(8, j, k)] = INFINITY;
      medium.Albedo[medium.Index(8, j, k)] = 0.5f;
    }
  }
  medium.Emission[medium.Index(3, 4, 8)] = 10.0f;
  MonteCarloSettings walkSettings;
  walkSettings.Histories = 4000000;
  walkSettings.Seed = 7;
  MonteCarloResult walk;
  ASSERT_TRUE(MonteCarlo(medium, walkSettings).Solve(walk));
  const std::array<double, 6> behind = { 10.0, 16.0, 0.0, 9.0, 0.0, 16.0 };
  std::vector<float> walkG(walk.IncidentRadiation.begin(), walk.IncidentRadiation.end());
  std::vector<float> walkError(walk.StandardError.begin(), walk.StandardError.end());
  const double reference = test::BoxMean(medium, walkG, behind);
  const double error = test::BoxMean(medium, walkError, behind);
  for (DirectLighting direct : { DirectLighting::On, DirectLighting::Off })
  {
    const SolverResult result = SolveWith(medium, 8, direct);
    const double g = test::BoxMean(medium, result.IncidentRadiation, behind);
    std::printf("behind the wall, direct light %s: G %.5g, Monte Carlo %.5g (+- %.2g): %+.4f\n",
      GetChoiceToken(direct).c_str(), g, reference, error, g / reference - 1.0);
    EXPECT_NEAR(g, reference, 3.0 * error + 0.1 * reference) << GetChoiceToken(direct);
    EXPECT_NEAR(result.AbsorbedPower[0] + result.EscapedPower[0], result.EmittedPower[0],
      1e-3 * result.EmittedPower[0]);
  }
}

TEST(SmallSources, EnergyBalancesWithTheDirectLight)
{
  // The balance emitted = absorbed + escaped, as without the direct light, on scattering scenes:
  // thick voxels around a point source, an opaque block with anisotropic haze, a wall, and the
  // lounge through the hierarchy.
  struct Case
  {
    const char* Scene;
    int Size;
    std::map<std::string, double> Parameters;
    int Levels;
  };
  const Case cases[] = { { "point-source", 17, { { "c", 0.5 }, { "width", 8.0 } }, 0 },
    { "haze-block", 16, { { "g", 0.6 } }, 0 }, { "wall", 16, {}, 0 }, { "lounge", 16, {}, 1 } };
  for (const Case& c : cases)
  {
    const Medium medium = ToMedium(SceneLibrary::Make(c.Scene, c.Size, c.Parameters));
    const SolverResult result = SolveWith(medium, 4, DirectLighting::On, c.Levels);
    ASSERT_TRUE(result.Direct.Ran) << c.Scene;
    std::printf("%s: balance %.2e, direct correction %.4f .. %.4f\n", c.Scene,
      test::EnergyImbalance(result), result.Direct.SmallestCorrection,
      result.Direct.LargestCorrection);
    EXPECT_LT(test::EnergyImbalance(result), 1e-3) << c.Scene;
  }
}

TEST(SmallSources, TheLoungeIsCloserToAFinerCubeWithTheDirectLight)
{
  // The lounge's lamp seen by R = 4 pixels per face, with and without the direct light, against
  // R = 16 without it: the direct light brings the coarse cube closer.
  const Medium medium = ToMedium(SceneLibrary::Make("lounge", 16, {}));
  const SolverResult reference = SolveWith(medium, 16, DirectLighting::Off);
  const auto distance = [&](const SolverResult& result)
  {
    double squares = 0.0, norm = 0.0;
    for (std::size_t n = 0; n < reference.IncidentRadiation.size(); ++n)
    {
      const double d = result.IncidentRadiation[n] - reference.IncidentRadiation[n];
      squares += d * d;
      norm += static_cast<double>(reference.IncidentRadiation[n]) * reference.IncidentRadiation[n];
    }
    return std::sqrt(squares / norm);
  };
  const double with = distance(SolveWith(medium, 4, DirectLighting::On));
  const double without = distance(SolveWith(medium, 4, DirectLighting::Off));
  std::printf("lounge 16^3 at R = 4 against R = 16: %.4f with the direct light, %.4f without\n",
    with, without);
  EXPECT_LT(with, without);
}
