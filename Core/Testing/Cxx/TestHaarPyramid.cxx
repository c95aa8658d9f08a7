// SPDX-License-Identifier: BSD-3-Clause
// The non-standard 3D Haar decomposition (paper §2.3): analysis then synthesis reproduces
// the input to round-off on any grid size, and the lowpass at level m is the block average.
#include "HaarPyramid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace globalcube;

namespace
{
std::vector<float> RandomField(std::size_t values, unsigned seed)
{
  std::mt19937 generator(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::vector<float> field(values);
  for (float& value : field)
  {
    value = uniform(generator);
  }
  return field;
}
} // namespace

TEST(HaarPyramid, SynthesisReproducesTheInputOnOddAndPowerOfTwoGrids)
{
  for (const std::array<int, 3>& extent :
    { std::array<int, 3>{ 16, 16, 16 }, std::array<int, 3>{ 17, 23, 31 },
      std::array<int, 3>{ 1, 9, 1 }, std::array<int, 3>{ 5, 1, 3 } })
  {
    for (int channels : { 1, 3 })
    {
      const std::size_t voxels = static_cast<std::size_t>(extent[0]) * extent[1] * extent[2];
      const std::vector<float> field = RandomField(voxels * channels, 7);
      const HaarPyramid pyramid(field, extent, channels, HaarPyramid::GetMaximumLevels(extent));
      const std::vector<float> rebuilt = pyramid.Synthesize();
      ASSERT_EQ(rebuilt.size(), field.size());
      double worst = 0.0;
      for (std::size_t n = 0; n < field.size(); ++n)
      {
        worst = std::max(worst, std::fabs(static_cast<double>(rebuilt[n]) - field[n]));
      }
      EXPECT_LT(worst, 1e-5) << extent[0] << " x " << extent[1] << " x " << extent[2];
      EXPECT_EQ(pyramid.GetExtent(pyramid.GetNumberOfLevels()), (std::array<int, 3>{ 1, 1, 1 }));
    }
  }
}

TEST(HaarPyramid, LowpassIsTheBlockAverageOfTheVoxelsPresent)
{
  const std::array<int, 3> extent = { 13, 6, 9 };
  const std::size_t voxels = static_cast<std::size_t>(extent[0]) * extent[1] * extent[2];
  const std::vector<float> field = RandomField(voxels, 3);
  const HaarPyramid pyramid(field, extent, 1, 3);
  for (int m = 1; m <= 3; ++m)
  {
    const std::array<int, 3>& cells = pyramid.GetExtent(m);
    const int width = 1 << m;
    for (int k = 0; k < cells[2]; ++k)
    {
      for (int j = 0; j < cells[1]; ++j)
      {
        for (int i = 0; i < cells[0]; ++i)
        {
          double sum = 0.0;
          int count = 0;
          for (int z = k * width; z < std::min(extent[2], (k + 1) * width); ++z)
          {
            for (int y = j * width; y < std::min(extent[1], (j + 1) * width); ++y)
            {
              for (int x = i * width; x < std::min(extent[0], (i + 1) * width); ++x)
              {
                sum += field[(static_cast<std::size_t>(z) * extent[1] + y) * extent[0] + x];
                ++count;
              }
            }
          }
          const std::size_t cell = (static_cast<std::size_t>(k) * cells[1] + j) * cells[0] + i;
          EXPECT_NEAR(pyramid.GetLowpass(m)[cell], sum / count, 1e-6)
            << "level " << m << " cell " << i << " " << j << " " << k;
        }
      }
    }
  }
}

TEST(HaarPyramid, ConstantFieldsHaveNoDetail)
{
  const std::array<int, 3> extent = { 7, 10, 5 };
  const std::vector<float> field(7 * 10 * 5, 2.5f);
  const HaarPyramid pyramid(field, extent, 1, 4);
  for (int m = 1; m <= pyramid.GetNumberOfLevels(); ++m)
  {
    for (float detail : pyramid.GetDetails(m))
    {
      EXPECT_EQ(detail, 0.0f);
    }
    for (float average : pyramid.GetLowpass(m))
    {
      EXPECT_FLOAT_EQ(average, 2.5f);
    }
  }
  EXPECT_THROW(HaarPyramid(field, extent, 1, 5), std::invalid_argument);
}
