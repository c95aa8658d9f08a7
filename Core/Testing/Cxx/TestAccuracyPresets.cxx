// SPDX-License-Identifier: BSD-3-Clause
// The accuracy presets (AccuracyPresets.h): each fixes the settings it names whatever was set by
// hand, the faster ones use the hierarchy and the multi-level gather only on grids large enough
// to profit (docs/accuracy.md, "The presets"), and Custom changes nothing.
#include "AccuracyPresets.h"
#include "Medium.h"

#include <gtest/gtest.h>

#include <array>

using namespace globalcube;

namespace
{
Medium Grid(const std::array<int, 3>& extent)
{
  return Medium(extent, { 1.0, 1.0, 1.0 }, 1);
}

/// Settings set by hand to values no preset chooses.
SolverSettings ByHand()
{
  SolverSettings settings;
  settings.FrameBufferSize = 12;
  settings.ConvergenceTolerance = 0.05;
  settings.HierarchyLevels = 1;
  settings.FinalGathers = 3;
  settings.GatherLevels = 3;
  settings.GatherFootprint = 0.5;
  settings.LevelFrameBufferSizes = { 6 };
  return settings;
}
} // namespace

TEST(AccuracyPresets, CustomKeepsWhatWasSetByHand)
{
  const SolverSettings set = ByHand();
  const SolverSettings custom = ApplyAccuracy(Accuracy::Custom, Grid({ 64, 64, 64 }), set);
  EXPECT_EQ(custom.FrameBufferSize, set.FrameBufferSize);
  EXPECT_EQ(custom.ConvergenceTolerance, set.ConvergenceTolerance);
  EXPECT_EQ(custom.HierarchyLevels, set.HierarchyLevels);
  EXPECT_EQ(custom.FinalGathers, set.FinalGathers);
  EXPECT_EQ(custom.GatherLevels, set.GatherLevels);
  EXPECT_EQ(custom.GatherFootprint, set.GatherFootprint);
  EXPECT_EQ(custom.LevelFrameBufferSizes, set.LevelFrameBufferSizes);
}

TEST(AccuracyPresets, ThePresetsReplaceWhatWasSetByHand)
{
  for (const Accuracy accuracy :
    { Accuracy::Draft, Accuracy::Balanced, Accuracy::Precise, Accuracy::Reference })
  {
    const SolverSettings preset = ApplyAccuracy(accuracy, Grid({ 16, 16, 16 }), ByHand());
    EXPECT_NE(preset.FrameBufferSize, 12);
    EXPECT_LT(preset.ConvergenceTolerance, 0.05);
    EXPECT_EQ(preset.HierarchyLevels, 0) << "a 16^3 grid runs flat";
    EXPECT_EQ(preset.GatherLevels, limits::MinimumGatherLevels)
      << "a 16^3 grid gathers single-level";
    EXPECT_EQ(preset.GatherFootprint, defaults::GatherFootprint);
    EXPECT_TRUE(preset.LevelFrameBufferSizes.empty());
  }
}

TEST(AccuracyPresets, TheFasterPresetsScaleWithTheGrid)
{
  for (const Accuracy accuracy : { Accuracy::Draft, Accuracy::Balanced })
  {
    // The longest axis decides: a slab is as large as its largest extent.
    const SolverSettings mid = ApplyAccuracy(accuracy, Grid({ 32, 8, 8 }), ByHand());
    EXPECT_GT(mid.HierarchyLevels, 0);
    EXPECT_EQ(mid.GatherLevels, limits::MinimumGatherLevels);
    const SolverSettings large = ApplyAccuracy(accuracy, Grid({ 8, 64, 16 }), ByHand());
    EXPECT_GT(large.HierarchyLevels, 0);
    EXPECT_EQ(large.GatherLevels, limits::MaximumGatherLevels) << "as many levels as the grid has";
    EXPECT_EQ(large.GatherFootprint, defaults::GatherFootprint);
  }
  for (const Accuracy accuracy : { Accuracy::Precise, Accuracy::Reference })
  {
    const SolverSettings large = ApplyAccuracy(accuracy, Grid({ 64, 64, 64 }), ByHand());
    EXPECT_EQ(large.HierarchyLevels, 0);
    EXPECT_EQ(large.GatherLevels, limits::MinimumGatherLevels);
  }
}
