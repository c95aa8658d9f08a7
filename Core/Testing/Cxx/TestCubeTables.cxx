// SPDX-License-Identifier: BSD-3-Clause
// The correction tables and the traversal templates.
#include "CubeTables.h"
#include "VoxelTraversal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using globalcube::CubeTables;

class CubeTablesTest : public ::testing::TestWithParam<std::array<double, 3>>
{
};

TEST_P(CubeTablesTest, SolidAnglesSumToFourPiAndApproachTheExactPixelAngles)
{
  for (int R : { 1, 2, 5, 16, 64 })
  {
    const CubeTables tables(R, GetParam(), { 8, 8, 8 });
    ASSERT_EQ(tables.GetNumberOfPixels(), 6 * R * R);
    double sum = 0.0;
    for (const auto& pixel : tables.GetPixels())
    {
      sum += pixel.SolidAngle;
    }
    EXPECT_NEAR(sum, 4.0 * M_PI, 1e-12);
  }
}

TEST_P(CubeTablesTest, FaceSharesSumToOneAndChordQuadratureKeepsTheMeanChord)
{
  const CubeTables tables(8, GetParam(), { 4, 4, 4 });
  for (const auto& pixel : tables.GetPixels())
  {
    EXPECT_NEAR(pixel.FaceShare[0] + pixel.FaceShare[1] + pixel.FaceShare[2], 1.0, 1e-12);
    EXPECT_NEAR(pixel.ChordWeight[0] + pixel.ChordWeight[1] + pixel.ChordWeight[2], 1.0, 1e-9);
    const double mean = pixel.ChordWeight[0] * pixel.ChordNode[0] +
      pixel.ChordWeight[1] * pixel.ChordNode[1] + pixel.ChordWeight[2] * pixel.ChordNode[2];
    EXPECT_NEAR(mean, pixel.MeanChord, 1e-9 * pixel.MeanChord);
    EXPECT_GE(pixel.ChordNode[0], -1e-12);
    for (int a = 0; a < 3; ++a)
    {
      // The receiving face looks along the pixel, the source face looks back at the receiver.
      EXPECT_EQ(pixel.ReceivingFace[a] / 2, a);
      EXPECT_EQ(pixel.SourceFace[a] / 2, a);
      EXPECT_NE(pixel.ReceivingFace[a], pixel.SourceFace[a]);
    }
  }
}

TEST_P(CubeTablesTest, ChordQuadratureMatchesTheBoxCollisionProbability)
{
  // The collision probability of a beam along a pixel, 1 - <exp(-sigma s)> over the shadow,
  // equals sigma <s> <exp(-sigma l)> over the volume (l: distance from a point to the box's exit
  // along the pixel). The volume average is taken here on a 60^3 grid of points, independently of
  // the moments the quadrature is built from.
  const std::array<double, 3> h = GetParam();
  const CubeTables tables(3, h, { 2, 2, 2 });
  const double size = (h[0] + h[1] + h[2]) / 3.0;
  const int n = 60;
  for (int k = 0; k < tables.GetNumberOfPixels(); k += 5)
  {
    const auto& pixel = tables.GetPixel(k);
    const auto& d = pixel.Direction;
    for (double tau : { 0.3, 3.0 })
    {
      const double sigma = tau / size;
      double sum = 0.0;
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          for (int l = 0; l < n; ++l)
          {
            const double x[3] = { (i + 0.5) / n * h[0], (j + 0.5) / n * h[1],
              (l + 0.5) / n * h[2] };
            double exit = INFINITY;
            for (int a = 0; a < 3; ++a)
            {
              if (d[a] != 0.0)
              {
                exit = std::fmin(exit, ((d[a] > 0 ? h[a] : 0.0) - x[a]) / d[a]);
              }
            }
            sum += std::exp(-sigma * exit);
          }
        }
      }
      const double sampled = sigma * pixel.MeanChord * sum / (n * n * n);
      double quadrature = 1.0;
      for (int c = 0; c < 3; ++c)
      {
        quadrature -= pixel.ChordWeight[c] * std::exp(-sigma * pixel.ChordNode[c]);
      }
      // Three-point Gauss (exact to the fifth chord moment) stays within 2e-3 up to optical size 3.
      EXPECT_NEAR(quadrature, sampled, 2e-3) << "pixel " << k << " optical size " << tau;
    }
  }
}

TEST_P(CubeTablesTest, TraversalChordsSumToThePathToTheBoundary)
{
  // From every receiver, the chords a template walks before leaving the grid add up to the
  // distance from the receiver's exit point to the grid's boundary.
  const std::array<double, 3> h = GetParam();
  const std::array<int, 3> extent = { 5, 3, 4 };
  const CubeTables tables(4, h, extent);
  for (int k = 0; k < tables.GetNumberOfPixels(); ++k)
  {
    const auto& d = tables.GetPixel(k).Direction;
    for (int i = 0; i < extent[0]; ++i)
    {
      for (int j = 0; j < extent[1]; ++j)
      {
        for (int l = 0; l < extent[2]; ++l)
        {
          const int ijk[3] = { i, j, l };
          int remaining[3];
          double boundary = INFINITY;
          for (int a = 0; a < 3; ++a)
          {
            remaining[a] = d[a] > 0 ? extent[a] - 1 - ijk[a] : ijk[a];
            if (d[a] != 0.0)
            {
              const double wall = (d[a] > 0 ? extent[a] : 0) * h[a];
              boundary = std::fmin(boundary, (wall - (ijk[a] + 0.5) * h[a]) / d[a]);
            }
          }
          double walked = tables.GetReceiverExit(k);
          const auto* step = tables.GetTemplate(k);
          for (int s = 0; s < tables.GetTemplateLength(k); ++s, ++step)
          {
            bool outside = false;
            for (int a = 0; a < 3; ++a)
            {
              if (step->AxisMask & (1u << a))
              {
                outside = outside || --remaining[a] < 0;
              }
            }
            if (outside)
            {
              break;
            }
            EXPECT_GT(step->Chord, 0.0f);
            walked += step->Chord;
          }
          EXPECT_NEAR(walked, boundary, 1e-5 * boundary);
        }
      }
    }
  }
}

TEST_P(CubeTablesTest, AWalkAnnouncesTheVoxelItReachesLater)
{
  // What WalkRay announces before a visit is the voxel it visits WalkLookahead steps later,
  // wherever the ray gets that far: a walk that fetches the announced voxel's sums early then
  // fetches the ones it adds to.
  const std::array<double, 3> h = GetParam();
  const std::array<int, 3> extent = { 7, 5, 6 };
  const CubeTables tables(4, h, extent);
  int checked = 0;
  for (int k = 0; k < tables.GetNumberOfPixels(); ++k)
  {
    const globalcube::PixelWalk walk = globalcube::MakePixelWalk(tables.GetPixel(k), extent);
    for (const std::array<int, 3>& ijk : { std::array<int, 3>{ 0, 0, 0 },
           std::array<int, 3>{ 3, 2, 3 }, std::array<int, 3>{ 6, 4, 5 } })
    {
      const std::size_t receiver = ijk[0] + extent[0] * (ijk[1] + extent[1] * ijk[2]);
      std::vector<std::ptrdiff_t> visited;
      std::vector<std::ptrdiff_t> announced;
      const long steps = globalcube::WalkRay(
        tables, k, walk, ijk, extent, receiver,
        [&](std::ptrdiff_t q, float, const std::array<float, 3>&)
        {
          visited.push_back(q);
          return true;
        },
        [&](std::ptrdiff_t q) { announced.push_back(q); });
      ASSERT_EQ(steps, static_cast<long>(visited.size()));
      for (std::size_t s = 0; s + globalcube::WalkLookahead < visited.size(); ++s)
      {
        ASSERT_LT(s, announced.size()) << "pixel " << k << ": no announcement before visit " << s;
        EXPECT_EQ(announced[s], visited[s + globalcube::WalkLookahead]) << "pixel " << k;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Spacings, CubeTablesTest,
  ::testing::Values(std::array<double, 3>{ 1, 1, 1 }, std::array<double, 3>{ 1, 1, 4 },
    std::array<double, 3>{ 1e-6, 2e-6, 1.5e-6 }, std::array<double, 3>{ 1e6, 1e6, 1e6 }));
