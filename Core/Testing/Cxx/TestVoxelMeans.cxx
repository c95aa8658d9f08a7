// SPDX-License-Identifier: BSD-3-Clause
// G averaged over each voxel from the centres' G: exact for quadratic fields, nothing taken across
// a vacuum boundary, a surface, an empty or an uncomputed voxel, per channel, never negative.
#include "Medium.h"
#include "VoxelMeans.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

using namespace globalcube;

namespace
{
/// The mean over voxel (i, j, k) of x^2 + 2 y^2 + 3 z^2 (voxel centres at (i + 0.5) h).
double QuadraticMean(const Medium& medium, int i, int j, int k, bool centreOnly)
{
  const std::array<double, 3>& h = medium.GetSpacing();
  const double c[3] = { (i + 0.5) * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2] };
  double value = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    value += (a + 1) * (c[a] * c[a] + (centreOnly ? 0.0 : h[a] * h[a] / 12.0));
  }
  return value;
}

std::vector<float> QuadraticCentres(const Medium& medium)
{
  const std::array<int, 3>& n = medium.GetExtent();
  std::vector<float> g(medium.GetNumberOfVoxels());
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        g[medium.Index(i, j, k)] = static_cast<float>(QuadraticMean(medium, i, j, k, true));
      }
    }
  }
  return g;
}
} // namespace

TEST(VoxelMeans, QuadraticFieldsAreAveragedExactlyInside)
{
  Medium medium({ 5, 4, 6 }, { 0.5, 1.0, 2.0 }, 1);
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), 1.0f);
  std::vector<float> g = QuadraticCentres(medium);
  CentresToVoxelMeans(medium, {}, g);
  const std::array<int, 3>& n = medium.GetExtent();
  for (int k = 1; k + 1 < n[2]; ++k)
  {
    for (int j = 1; j + 1 < n[1]; ++j)
    {
      for (int i = 1; i + 1 < n[0]; ++i)
      {
        const double exact = QuadraticMean(medium, i, j, k, false);
        EXPECT_NEAR(g[medium.Index(i, j, k)], exact, 1e-5 * exact) << i << " " << j << " " << k;
      }
    }
  }
}

TEST(VoxelMeans, NothingIsTakenAcrossTheBoundaryASurfaceOrAnEmptyOrUncomputedVoxel)
{
  Medium medium({ 5, 3, 3 }, { 1.0, 1.0, 1.0 }, 1);
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), 1.0f);
  const std::vector<float> centres = QuadraticCentres(medium);
  const double xz = 1.0 / 12.0 + 3.0 / 12.0; // what the x and z axes add inside (h = 1)

  // On the grid's boundary in y: x and z only.
  std::vector<float> g = centres;
  CentresToVoxelMeans(medium, {}, g);
  EXPECT_NEAR(g[medium.Index(2, 0, 1)], centres[medium.Index(2, 0, 1)] + xz, 1e-5);

  // An opaque neighbour in x: y and z only; the opaque voxel keeps its surface's G.
  medium.Extinction[medium.Index(3, 1, 1)] = INFINITY;
  g = centres;
  CentresToVoxelMeans(medium, {}, g);
  EXPECT_NEAR(g[medium.Index(2, 1, 1)], centres[medium.Index(2, 1, 1)] + 5.0 / 12.0, 1e-5);
  EXPECT_EQ(g[medium.Index(3, 1, 1)], centres[medium.Index(3, 1, 1)]);

  // An uncomputed neighbour in z (and the uncomputed voxel stays as it is).
  medium.Extinction[medium.Index(3, 1, 1)] = 1.0f;
  std::vector<std::uint8_t> computed(medium.GetNumberOfVoxels(), 1);
  computed[medium.Index(2, 1, 2)] = 0;
  g = centres;
  CentresToVoxelMeans(medium, computed, g);
  EXPECT_NEAR(g[medium.Index(2, 1, 1)], centres[medium.Index(2, 1, 1)] + 3.0 / 12.0, 1e-5);
  EXPECT_EQ(g[medium.Index(2, 1, 2)], centres[medium.Index(2, 1, 2)]);

  // An empty neighbour in z, computed or not: the same; the empty voxel keeps its centre's G.
  medium.Extinction[medium.Index(2, 1, 2)] = 0.0f;
  g = centres;
  CentresToVoxelMeans(medium, {}, g);
  EXPECT_NEAR(g[medium.Index(2, 1, 1)], centres[medium.Index(2, 1, 1)] + 3.0 / 12.0, 1e-5);
  EXPECT_EQ(g[medium.Index(2, 1, 2)], centres[medium.Index(2, 1, 2)]);
}

TEST(VoxelMeans, EachChannelOnItsOwnAndAPeakStaysPositive)
{
  Medium medium({ 5, 5, 5 }, { 1.0, 1.0, 1.0 }, 2);
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), 1.0f);
  const std::size_t centre = medium.Index(2, 2, 2);
  // Channel 1 sees a surface beside the centre in x.
  medium.Extinction[medium.Index(3, 2, 2) * 2 + 1] = INFINITY;
  std::vector<float> g(medium.GetNumberOfVoxels() * 2, 0.0f);
  g[centre * 2] = 1.0f;
  g[centre * 2 + 1] = 1.0f;
  CentresToVoxelMeans(medium, {}, g);
  // A lone peak loses 2 / 24 of itself per axis: three axes in channel 0, two in channel 1.
  EXPECT_NEAR(g[centre * 2], 0.75, 1e-6);
  EXPECT_NEAR(g[centre * 2 + 1], 1.0 - 4.0 / 24.0, 1e-6);
  // Its neighbours gain 1 / 24 of it along their axis.
  EXPECT_NEAR(g[medium.Index(2, 2, 1) * 2], 1.0 / 24.0, 1e-7);
}
