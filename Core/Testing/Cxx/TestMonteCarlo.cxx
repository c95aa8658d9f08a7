// SPDX-License-Identifier: BSD-3-Clause
// The Monte Carlo reference solver on its own: against an exact solution, energy bookkeeping,
// determinism, and how the distance of an estimate from a walk is measured.
#include "MonteCarlo.h"
#include "SceneLibrary.h"
#include "CoreTestHelpers.h"

#include <gtest/gtest.h>

#include <cmath>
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
