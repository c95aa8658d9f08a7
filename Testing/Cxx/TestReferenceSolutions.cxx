// SPDX-License-Identifier: BSD-3-Clause
// The flat global cube against the external reference solutions in ../shared/reference.
#include "TestHelpers.h"

#include <gtest/gtest.h>

using namespace globalcube;

TEST(ReferenceSolutions, IsothermalCubeCentreWithinOnePercent)
{
  for (const auto& row : test::ReadReference("isothermal_cube.csv"))
  {
    const Medium medium =
      ToMedium(SceneLibrary::Make("isothermal-cube", 32, { { "kappa", row.at("kappa") } }));
    const SolverResult result = test::Solve(medium, 32);
    // The centre of the cube is the corner shared by the 8 central voxels.
    const double centre = test::BoxMean(
      medium, result.IncidentRadiation, { 0.46, 0.54, 0.46, 0.54, 0.46, 0.54 });
    EXPECT_NEAR(centre, row.at("G_centre"), 0.01 * row.at("G_centre")) << "kappa " << row.at("kappa");
    EXPECT_LT(test::EnergyImbalance(result), 1e-3);
  }
}

TEST(ReferenceSolutions, BurnsChristonDivergenceOfFluxWithinThreePercent)
{
  const Medium medium = ToMedium(SceneLibrary::Make("burns-christon", 41));
  const SolverResult result = test::Solve(medium, 32);
  const double h = medium.GetSpacing()[0];
  int compared = 0;
  for (const auto& row : test::ReadReference("burns_christon.csv"))
  {
    // G linearly interpolated between the voxel centres (i + 0.5) h on the line (x, 0.5, 0.5);
    // kappa is the benchmark's continuous absorption at x.
    const double x = row.at("x");
    const double position = x / h - 0.5;
    const int i = static_cast<int>(std::floor(position));
    if (i < 0 || i + 1 >= medium.GetExtent()[0])
    {
      continue;
    }
    const double t = position - i;
    const double G = (1.0 - t) * result.IncidentRadiation[medium.Index(i, 20, 20)] +
      t * result.IncidentRadiation[medium.Index(i + 1, 20, 20)];
    const double kappa = 0.9 * (1.0 - 2.0 * std::fabs(x - 0.5)) + 0.1;
    const double divQ = kappa * (4.0 - G);
    EXPECT_NEAR(divQ, row.at("divQ"), 0.03 * row.at("divQ")) << "x = " << x;
    ++compared;
  }
  EXPECT_GE(compared, 15);
}

TEST(ReferenceSolutions, ScatteringCubeCentreBoxWithinTwoPercentPlusThreeSigma)
{
  for (const auto& row : test::ReadReference("scattering_cube.csv"))
  {
    const Medium medium = ToMedium(SceneLibrary::Make(
      "scattering-cube", 20, { { "beta", row.at("beta") }, { "albedo", row.at("albedo") } }));
    const SolverResult result = test::Solve(medium, 16);
    ASSERT_TRUE(result.Converged);
    const double box = test::BoxMean(
      medium, result.IncidentRadiation, { 0.4, 0.6, 0.4, 0.6, 0.4, 0.6 });
    const double reference = row.at("G_centre_box");
    EXPECT_NEAR(box, reference, 0.02 * reference + 3.0 * row.at("G_centre_box_sigma"))
      << "beta " << row.at("beta") << " albedo " << row.at("albedo");
    EXPECT_LT(test::EnergyImbalance(result), 1e-3);
  }
}
