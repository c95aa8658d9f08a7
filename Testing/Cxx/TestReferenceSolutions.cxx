// SPDX-License-Identifier: BSD-3-Clause
// The flat global cube against the external reference solutions in Testing/Data/Reference
// (README.md there says where each comes from).
#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>
#include <iostream>
#include <ostream>

using namespace globalcube;

TEST(ReferenceSolutions, IsothermalCubeCentreWithinOnePercent)
{
  for (const auto& row : test::ReadReference("isothermal_cube.csv"))
  {
    const Medium medium =
      ToMedium(SceneLibrary::Make("isothermal-cube", 32, { { "kappa", row.at("kappa") } }));
    const SolverResult result = test::SolveOnTestBackend(medium, 32);
    // The centre of the cube is the corner shared by the 8 central voxels.
    const double centre =
      test::BoxMean(medium, result.IncidentRadiation, { 0.46, 0.54, 0.46, 0.54, 0.46, 0.54 });
    std::cout << "isothermal cube kappa " << row.at("kappa") << ": G centre " << centre
              << ", reference " << row.at("G_centre") << ", relative difference "
              << centre / row.at("G_centre") - 1.0 << "\n";
    EXPECT_NEAR(centre, row.at("G_centre"), 0.01 * row.at("G_centre"))
      << "kappa " << row.at("kappa");
    EXPECT_LT(test::EnergyImbalance(result), 1e-3);
  }
}

TEST(ReferenceSolutions, BurnsChristonDivergenceOfFluxWithinThreePercent)
{
  const Medium medium = ToMedium(SceneLibrary::Make("burns-christon", 41));
  const SolverResult result = test::SolveOnTestBackend(medium, 32);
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
    std::cout << "Burns-Christon x " << x << ": divQ " << divQ << ", reference " << row.at("divQ")
              << ", relative difference " << divQ / row.at("divQ") - 1.0 << "\n";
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
    const SolverResult result = test::SolveOnTestBackend(medium, 16);
    ASSERT_TRUE(result.Converged);
    const double box =
      test::BoxMean(medium, result.IncidentRadiation, { 0.4, 0.6, 0.4, 0.6, 0.4, 0.6 });
    const double reference = row.at("G_centre_box");
    std::cout << "scattering cube beta " << row.at("beta") << " albedo " << row.at("albedo")
              << ": G centre box " << box << ", reference " << reference << " +- "
              << row.at("G_centre_box_sigma") << ", relative difference " << box / reference - 1.0
              << "\n";
    EXPECT_NEAR(box, reference, 0.02 * reference + 3.0 * row.at("G_centre_box_sigma"))
      << "beta " << row.at("beta") << " albedo " << row.at("albedo");
  }
}

namespace
{
/// 4 pi r^2 G averaged over the voxels whose centres lie within half a voxel of radius r (in mean
/// free paths) from the centre voxel: the shell average removes the ray effect of the gather.
double ShellAverage(const Medium& medium, const std::vector<float>& G, double r)
{
  const std::array<int, 3>& n = medium.GetExtent();
  const double h = medium.GetSpacing()[0];
  const int c = n[0] / 2;
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        const double distance =
          h * std::sqrt(double((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c)));
        if (std::fabs(distance - r) < 0.5 * h)
        {
          sum += 4.0 * M_PI * distance * distance * G[medium.Index(i, j, k)];
          ++count;
        }
      }
    }
  }
  EXPECT_GT(count, 0);
  return sum / count;
}

/**
 * 4 pi r^2 phi of row @p row of the point source's reference, averaged over a voxel of edge
 * @p h at the source and one at the receiver, as the scene's one-voxel source and the voxel means
 * of IncidentRadiation are. To second order each average adds h^2 / 24 lap(phi); lap(phi) / phi
 * follows from the first two derivatives of ln(4 pi r^2 phi), taken from the parabola through
 * the row and its two neighbours.
 */
double VoxelAveragedReference(const std::vector<std::map<std::string, double>>& reference,
  std::size_t row, const std::string& column, double h)
{
  const double r[3] = { reference[row - 1].at("r_mfp"), reference[row].at("r_mfp"),
    reference[row + 1].at("r_mfp") };
  const double f[3] = { std::log(reference[row - 1].at(column)),
    std::log(reference[row].at(column)), std::log(reference[row + 1].at(column)) };
  const double lower = (f[1] - f[0]) / (r[1] - r[0]), upper = (f[2] - f[1]) / (r[2] - r[1]);
  const double second = 2.0 * (upper - lower) / (r[2] - r[0]);
  const double first = lower + 0.5 * second * (r[1] - r[0]);
  // ln phi = ln(4 pi r^2 phi) - 2 ln r - ln 4 pi; lap(phi) / phi = phi''/phi + (2 / r) phi'/phi.
  const double slope = first - 2.0 / r[1];
  const double curvature = slope * slope + second + 2.0 / (r[1] * r[1]);
  const double laplacian = curvature + 2.0 / r[1] * slope;
  return reference[row].at(column) * (1.0 + h * h / 12.0 * laplacian);
}
} // namespace

/// One point-source run: scattering ratio c, box width and voxels, and the radii compared there.
struct PointSourceCase
{
  double C;
  double Width;
  int Size;
  std::vector<double> Radii;
};

void PrintTo(const PointSourceCase& c, std::ostream* os)
{
  *os << "c " << c.C << ", width " << c.Width << " mfp, " << c.Size << "^3";
}

class PointSource : public ::testing::TestWithParam<PointSourceCase>
{
};

TEST_P(PointSource, FourPiRSquaredPhiWithinFivePercent)
{
  // A unit source in the centre voxel of a box of Width mean free paths. The reference asks for
  // 10 / sqrt(1 - c) mean free paths to the boundary; to fit the default suite the boxes here are
  // smaller, and each radius is compared in a box where it lies at least 2 mean free paths inside.
  // The fine box (voxels 0.24 mfp: r = 1 is 4 source widths) serves r <= 3, a coarser, wider one
  // r = 5. The shell average over voxel centres within half a voxel of r removes the ray effect.
  // The reference is a point source's point values; the scene's source and the outputs are
  // voxels (VoxelAveragedReference).
  const PointSourceCase& param = GetParam();
  const auto reference = test::ReadReference("point_source.csv");
  const Medium medium = ToMedium(
    SceneLibrary::Make("point-source", param.Size, { { "c", param.C }, { "width", param.Width } }));
  const SolverResult result = test::SolveOnTestBackend(medium, 8, 1e-4);
  ASSERT_TRUE(result.Converged);
  const std::string column = param.C == 0.5 ? "c0.5" : "c0.9";
  int compared = 0;
  for (std::size_t row = 1; row + 1 < reference.size(); ++row)
  {
    const double r = reference[row].at("r_mfp");
    if (std::find(param.Radii.begin(), param.Radii.end(), r) == param.Radii.end())
    {
      continue;
    }
    const double measured = ShellAverage(medium, result.IncidentRadiation, r);
    const double expected =
      VoxelAveragedReference(reference, row, column, medium.GetSpacing()[0]);
    std::cout << "point source c " << param.C << " r " << r << ": 4 pi r^2 phi " << measured
              << ", reference " << reference[row].at(column) << " (over the voxels " << expected
              << "), relative difference " << measured / expected - 1.0 << "\n";
    EXPECT_NEAR(measured, expected, 0.05 * expected) << "c = " << param.C << ", r = " << r;
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<int>(param.Radii.size()));
}

INSTANTIATE_TEST_SUITE_P(ReferenceSolutions, PointSource,
  ::testing::Values(PointSourceCase{ 0.5, 10.0, 41, { 1.0, 2.0, 3.0 } },
    PointSourceCase{ 0.5, 16.0, 33, { 5.0 } },
    PointSourceCase{ 0.9, 10.0, 41, { 1.0, 2.0, 3.0 } }));
