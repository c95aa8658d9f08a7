// SPDX-License-Identifier: BSD-3-Clause
// Range checks of the medium: every bad value is named with its voxel.
#include "Medium.h"

#include <gtest/gtest.h>

#include <cmath>

using globalcube::Medium;

TEST(Medium, OpacityToExtinction)
{
  EXPECT_EQ(Medium::ExtinctionFromOpacity(0.0, 2.0), 0.0f);
  EXPECT_NEAR(Medium::ExtinctionFromOpacity(1.0 - std::exp(-1.0), 0.5), 2.0f, 1e-6);
  EXPECT_TRUE(std::isinf(Medium::ExtinctionFromOpacity(1.0, 1.0)));
}

TEST(Medium, ValidateNamesTheQuantityAndTheFirstBadVoxel)
{
  Medium medium({ 3, 2, 2 }, { 1, 1, 1 }, 1);
  EXPECT_EQ(medium.Validate(), "");
  medium.Emission[7] = NAN;
  EXPECT_NE(
    medium.Validate().find("emission nan at voxel 7 (i, j, k) = (1, 0, 1)"), std::string::npos)
    << medium.Validate();
  medium.Emission[7] = 0.0f;
  medium.Albedo[4] = 1.5f;
  EXPECT_NE(medium.Validate().find("albedo 1.5"), std::string::npos);
  medium.Albedo[4] = 1.0f;
  medium.Extinction[4] = INFINITY;
  medium.Emission[4] = 1.0f;
  EXPECT_NE(medium.Validate().find("no equilibrium"), std::string::npos);
}
