// SPDX-License-Identifier: BSD-3-Clause
#include "AccuracyPresets.h"

#include "Medium.h"

#include <algorithm>
#include <array>

namespace globalcube
{
namespace
{
/// Grids from this many voxels along their longest axis run hierarchically in the faster presets
/// (the hierarchy against the flat solve: docs/benchmarks.md, `bench threshold`; on smaller
/// grids: docs/accuracy.md).
constexpr int HierarchyExtent = 32;
/// Grids from this many voxels along their longest axis gather multi-level in the faster presets,
/// with as many levels as the grid has (on smaller grids a ray crosses too few voxels for the
/// coarse cells, whose steps cost more than a voxel's, to save time: docs/accuracy.md, "The
/// multi-level gather").
constexpr int MultiLevelGatherExtent = 64;
} // namespace

SolverSettings ApplyAccuracy(Accuracy accuracy, const Medium& medium, SolverSettings settings)
{
  const std::array<int, 3>& extent = medium.GetExtent();
  const int longest = *std::max_element(extent.begin(), extent.end());
  const bool large = longest >= HierarchyExtent;
  const int fastGatherLevels =
    longest >= MultiLevelGatherExtent ? limits::MaximumGatherLevels : limits::MinimumGatherLevels;
  switch (accuracy)
  {
    case Accuracy::Custom:
      return settings;
    case Accuracy::Draft:
      settings.FrameBufferSize = 4;
      settings.ConvergenceTolerance = 1e-2;
      settings.HierarchyLevels = large ? 2 : 0;
      settings.RadiosityThreshold = 0.3;
      settings.FinalGathers = 1;
      settings.GatherLevels = fastGatherLevels;
      break;
    case Accuracy::Balanced:
      settings.FrameBufferSize = 8;
      settings.ConvergenceTolerance = 1e-3;
      settings.HierarchyLevels = large ? 2 : 0;
      settings.RadiosityThreshold = 0.1;
      settings.FinalGathers = 2;
      settings.GatherLevels = fastGatherLevels;
      break;
    case Accuracy::Precise:
      settings.FrameBufferSize = 16;
      settings.ConvergenceTolerance = 1e-4;
      settings.HierarchyLevels = 0;
      settings.GatherLevels = limits::MinimumGatherLevels;
      break;
    case Accuracy::Reference:
      settings.FrameBufferSize = 64;
      settings.ConvergenceTolerance = 1e-6;
      settings.HierarchyLevels = 0;
      settings.GatherLevels = limits::MinimumGatherLevels;
      break;
  }
  settings.Acceleration = SolverSettings::AccelerationType::Auto;
  settings.EmissionThreshold = defaults::EmissionThreshold;
  settings.OpacityThreshold = defaults::OpacityThreshold;
  settings.LevelFrameBufferSizes.clear();
  settings.GatherFootprint = defaults::GatherFootprint;
  return settings;
}

} // namespace globalcube
