// SPDX-License-Identifier: BSD-3-Clause
// The coarse levels of the multi-level gather (GatherPyramid.h) and its rays (MultiLevelRay.h).
#include "CubeTables.h"
#include "GatherPyramid.h"
#include "Medium.h"
#include "MultiLevelRay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace
{
using namespace globalcube;

Medium UniformMedium(
  const std::array<int, 3>& extent, const std::array<double, 3>& spacing, float sigma)
{
  Medium medium(extent, spacing, 1);
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), sigma);
  return medium;
}

GatherSchedule Schedule(int levels, double footprint)
{
  GatherSchedule schedule;
  schedule.Levels = levels;
  schedule.Footprint = footprint;
  return schedule;
}

/// The ray of every pixel of receiver @p ijk, single-level and with @p pyramid.
template <class Check>
void CompareRays(const Medium& medium, const CubeTables& tables, const GatherPyramid& pyramid,
  const std::vector<float>& faces, const std::array<int, 3>& ijk, Check&& check)
{
  GatherPyramid::Radiance radiance;
  pyramid.Show(faces.data(), radiance);
  const std::size_t receiver = medium.Index(ijk[0], ijk[1], ijk[2]);
  for (int k = 0; k < tables.GetNumberOfPixels(); ++k)
  {
    const PixelWalk walk = MakePixelWalk(tables.GetPixel(k), medium.GetExtent());
    RayResult<1> fine;
    RayResult<1> multi;
    CompositeMultiLevelRay<1>(tables, k, walk, ijk, medium.GetExtent(), receiver,
      medium.Extinction.data(), faces.data(), CoarseView(), fine);
    CompositeMultiLevelRay<1>(tables, k, walk, ijk, medium.GetExtent(), receiver,
      medium.Extinction.data(), faces.data(), CoarseView{ &pyramid, &radiance }, multi);
    check(k, fine, multi);
  }
}

TEST(GatherPyramid, AUniformMediumWithUniformFacesGivesTheSingleLevelRay)
{
  const Medium medium = UniformMedium({ 21, 18, 16 }, { 1.0, 1.2, 0.8 }, 0.15f);
  const CubeTables tables(6, medium.GetSpacing(), medium.GetExtent());
  const GatherPyramid pyramid(medium, 6, Schedule(6, 4.0));
  ASSERT_GE(pyramid.GetNumberOfLevels(), 3);
  const std::vector<float> faces(medium.GetNumberOfVoxels() * FaceCount, 0.7f);
  long coarseRays = 0;
  for (const std::array<int, 3>& ijk : { std::array<int, 3>{ 0, 0, 0 },
         std::array<int, 3>{ 10, 9, 8 }, std::array<int, 3>{ 20, 3, 15 } })
  {
    CompareRays(medium, tables, pyramid, faces, ijk,
      [&](int k, const RayResult<1>& fine, const RayResult<1>& multi)
      {
        EXPECT_NEAR(multi.Radiance[0], fine.Radiance[0], 2e-5 * 0.7) << "pixel " << k;
        EXPECT_NEAR(multi.Transmittance[0], fine.Transmittance[0], 2e-5) << "pixel " << k;
        coarseRays += multi.Steps < fine.Steps ? 1 : 0;
      });
  }
  EXPECT_GT(coarseRays, 100); // the far rays take fewer, coarser steps
}

TEST(GatherPyramid, AnOpaqueWallBlocksAtEveryLevel)
{
  // A wall one voxel thick across x = 20 of a transparent grid: every ray from x < 20 that
  // travels towards +x far enough to reach it is blocked, single-level and multi-level.
  Medium medium = UniformMedium({ 40, 40, 40 }, { 1.0, 1.0, 1.0 }, 0.0f);
  for (int k = 0; k < 40; ++k)
  {
    for (int j = 0; j < 40; ++j)
    {
      medium.Extinction[medium.Index(20, j, k)] = std::numeric_limits<float>::infinity();
    }
  }
  const CubeTables tables(8, medium.GetSpacing(), medium.GetExtent());
  const GatherPyramid pyramid(medium, 8, Schedule(7, 8.0));
  const std::vector<float> faces(medium.GetNumberOfVoxels() * FaceCount, 1.0f);
  long blockedFar = 0;
  CompareRays(medium, tables, pyramid, faces, { 2, 20, 20 },
    [&](int k, const RayResult<1>& fine, const RayResult<1>& multi)
    {
      if (fine.Transmittance[0] == 0.0f)
      {
        EXPECT_EQ(multi.Transmittance[0], 0.0f) << "pixel " << k;
        blockedFar += multi.Steps < fine.Steps ? 1 : 0;
      }
    });
  EXPECT_GT(blockedFar, 10);
}

TEST(GatherPyramid, ShowTransposedIsTheTransposeOfShow)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  Medium medium({ 13, 9, 6 }, { 1.0, 0.7, 1.3 }, 2);
  for (float& sigma : medium.Extinction)
  {
    const float u = uniform(random);
    sigma = u < 0.1f ? std::numeric_limits<float>::infinity() : (u < 0.2f ? 0.0f : 3.0f * u);
  }
  const GatherPyramid pyramid(medium, 4, Schedule(5, 1.0));
  ASSERT_EQ(pyramid.GetNumberOfLevels(), 4);
  std::vector<float> faces(medium.GetNumberOfVoxels() * FaceCount * 2);
  for (float& face : faces)
  {
    face = uniform(random);
  }
  GatherPyramid::Radiance radiance;
  pyramid.Show(faces.data(), radiance);
  std::vector<std::vector<double>> weights(radiance.size());
  double forward = 0.0;
  for (std::size_t m = 0; m < radiance.size(); ++m)
  {
    for (float value : radiance[m])
    {
      weights[m].push_back(uniform(random));
      forward += weights[m].back() * value;
    }
  }
  std::vector<double> collection(faces.size(), 0.0);
  pyramid.ShowTransposed(weights, collection);
  double backward = 0.0;
  for (std::size_t n = 0; n < faces.size(); ++n)
  {
    backward += collection[n] * faces[n];
  }
  EXPECT_NEAR(backward, forward, 1e-5 * forward);
}

} // namespace
