// SPDX-License-Identifier: BSD-3-Clause
// The Monte Carlo reference solver on its own: against an exact solution, energy bookkeeping,
// determinism, and how the distance of an estimate from a walk is measured.
#include "MonteCarlo.h"
#include "SceneLibrary.h"
#include "CoreTestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace globalcube;

namespace
{
MonteCarloResult RunMonteCarlo(
  const Medium& medium, long long histories, int threads, std::uint64_t seed = 7)
{
  MonteCarloSettings settings;
  settings.Histories = histories;
  settings.Seed = seed;
  settings.NumberOfThreads = threads;
  MonteCarloResult result;
  EXPECT_TRUE(MonteCarlo(medium, settings).Solve(result));
  return result;
}
} // namespace

TEST(MonteCarlo, IsothermalCubeCentreMatchesExactQuadrature)
{
  const auto reference = test::ReadReference("isothermal_cube.csv");
  for (const auto& row : reference)
  {
    if (row.at("kappa") != 1.0)
    {
      continue;
    }
    const Medium medium = ToMedium(SceneLibrary::Make(
      "isothermal-cube", 16, std::map<std::string, double>{ { "kappa", row.at("kappa") } }));
    const MonteCarloResult result = RunMonteCarlo(medium, 2000000, 0);
    std::vector<float> g(result.IncidentRadiation.begin(), result.IncidentRadiation.end());
    std::vector<float> se(result.StandardError.begin(), result.StandardError.end());
    const std::array<double, 6> centre = { 0.4, 0.6, 0.4, 0.6, 0.4, 0.6 };
    const double mean = test::BoxMean(medium, g, centre);
    const double error = test::BoxMean(medium, se, centre);
    EXPECT_NEAR(mean, row.at("G_centre"), 0.01 * row.at("G_centre") + 3.0 * error);
  }
}

TEST(MonteCarlo, EnergyIsAccountedForExactly)
{
  const Medium medium = ToMedium(SceneLibrary::Make("haze-block", 12));
  const MonteCarloResult result = RunMonteCarlo(medium, 200000, 0);
  EXPECT_GT(result.EmittedPower[0], 0.0);
  EXPECT_NEAR(result.AbsorbedPower[0] + result.EscapedPower[0], result.EmittedPower[0],
    1e-9 * result.EmittedPower[0]);
}

TEST(MonteCarlo, SameSeedSameAnswerForAnyThreadCount)
{
  const Medium medium = ToMedium(SceneLibrary::Make("wall", 8));
  const MonteCarloResult one = RunMonteCarlo(medium, 50000, 1);
  const MonteCarloResult two = RunMonteCarlo(medium, 50000, 2);
  EXPECT_EQ(one.IncidentRadiation, two.IncidentRadiation);
  const MonteCarloResult other = RunMonteCarlo(medium, 50000, 2, 8);
  EXPECT_NE(one.IncidentRadiation, other.IncidentRadiation);
}

TEST(MonteCarlo, DistanceFromAWalkLeavesOutOpaqueVoxelsAndTheWalksOwnError)
{
  // haze-block's opaque block holds voxels whose walk G is its skin's light.
  const Medium medium = ToMedium(SceneLibrary::Make("haze-block", 8));
  const MonteCarloResult walk = RunMonteCarlo(medium, 400000, 0, 3);
  std::vector<double> scaled = walk.IncidentRadiation;
  for (std::size_t v = 0; v < scaled.size(); ++v)
  {
    scaled[v] *= std::isinf(medium.Extinction[v]) ? 100.0 : 1.1;
  }
  const WalkDistance same = MeasureAgainstWalk(medium, walk, walk.IncidentRadiation);
  EXPECT_EQ(same.Raw, 0.0);
  EXPECT_GT(same.WalkError, 0.0);
  EXPECT_EQ(same.GetEstimateError(), 0.0);
  EXPECT_NEAR(MeasureAgainstWalk(medium, walk, scaled).Raw, 0.1, 1e-12);

  // Another walk of as many histories is as far from the first as their errors together: its own
  // error, once the first's is taken out, is its own standard error.
  const MonteCarloResult other = RunMonteCarlo(medium, 400000, 0, 4);
  const WalkDistance distance = MeasureAgainstWalk(medium, walk, other.IncidentRadiation);
  const double ownError = MeasureAgainstWalk(medium, other, other.IncidentRadiation).WalkError;
  EXPECT_NEAR(distance.GetEstimateError(), ownError, 0.25 * ownError);
}

namespace
{
/// The solid angle of the rectangle [x1, x2] x [y1, y2] in a plane at distance d, the point's foot
/// at the origin.
double RectangleSolidAngle(double x1, double x2, double y1, double y2, double d)
{
  const auto corner = [d](double x, double y)
  { return std::atan(x * y / (d * std::sqrt(x * x + y * y + d * d))); };
  return corner(x2, y2) - corner(x1, y2) - corner(x2, y1) + corner(x1, y1);
}

/// The solid angle of the unit cube centred at @p c seen from @p p outside it: its faces that
/// face p.
double CubeSolidAngle(const std::array<double, 3>& p, const std::array<double, 3>& c)
{
  double omega = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double distance = std::fabs(p[a] - c[a]) - 0.5;
    if (distance > 0.0)
    {
      const int b = (a + 1) % 3;
      const int e = (a + 2) % 3;
      omega += RectangleSolidAngle(c[b] - 0.5 - p[b], c[b] + 0.5 - p[b], c[e] - 0.5 - p[e],
        c[e] + 0.5 - p[e], distance);
    }
  }
  return omega;
}
} // namespace

TEST(MonteCarlo, AnOpaqueBlackEmitterShowsItsRadianceOverItsSolidAngle)
{
  // One opaque black voxel of Source e in a void: G around it is e times the solid angle it
  // subtends, averaged over each voxel. Its light is born in the skin of its faces, by weight, so
  // a few million histories resolve G to a few per cent.
  const int n = 9;
  Medium medium({ n, n, n }, { 1, 1, 1 }, 1);
  const double e = 2.0;
  const std::array<double, 3> source = { 4.5, 4.5, 4.5 };
  const std::size_t centre = medium.Index(4, 4, 4);
  medium.Extinction[centre] = INFINITY;
  medium.Emission[centre] = static_cast<float>(e);
  const MonteCarloResult walk = RunMonteCarlo(medium, 4000000, 0);
  EXPECT_NEAR(walk.EscapedPower[0], 6.0 * M_PI * e, 0.01 * 6.0 * M_PI * e);

  // The voxel mean by the 3-point Gauss-Legendre rule per axis.
  const std::array<double, 3> node = { -std::sqrt(0.15), 0.0, std::sqrt(0.15) };
  const std::array<double, 3> weight = { 5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0 };
  double squaredRelativeError = 0.0;
  double squaredDeviations = 0.0;
  double largestDeviation = 0.0;
  int voxels = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        if (std::max({ std::abs(i - 4), std::abs(j - 4), std::abs(k - 4) }) < 2)
        {
          continue;
        }
        double exact = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          for (int b = 0; b < 3; ++b)
          {
            for (int c = 0; c < 3; ++c)
            {
              exact += weight[a] * weight[b] * weight[c] * e *
                CubeSolidAngle({ i + 0.5 + node[a], j + 0.5 + node[b], k + 0.5 + node[c] }, source);
            }
          }
        }
        const std::size_t v = medium.Index(i, j, k);
        const double deviation = (walk.IncidentRadiation[v] - exact) / walk.StandardError[v];
        squaredDeviations += deviation * deviation;
        largestDeviation = std::max(largestDeviation, std::fabs(deviation));
        squaredRelativeError += std::pow(walk.StandardError[v] / exact, 2);
        ++voxels;
      }
    }
  }
  // The deviations are the walk's noise: in units of their standard errors (each from 16
  // batches, a t distribution of 15 degrees of freedom, of variance 15/13) their mean square is
  // about 1.15, none far out.
  std::printf("mean square deviation %.3f, largest %.2f, RMS relative standard error %.4f\n",
    squaredDeviations / voxels, largestDeviation, std::sqrt(squaredRelativeError / voxels));
  EXPECT_GT(squaredDeviations / voxels, 0.8);
  EXPECT_LT(squaredDeviations / voxels, 1.6);
  EXPECT_LT(largestDeviation, 6.0);
  EXPECT_LT(std::sqrt(squaredRelativeError / voxels), 0.03);
}
