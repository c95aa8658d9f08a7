// SPDX-License-Identifier: BSD-3-Clause
/**
 * The paper's studies of the hierarchy (its results section), each a `globalcube bench` command
 * writing a CSV table and a PNG plot:
 * - `bench table1`: the hierarchical solve of a scene, elements and seconds per level and
 *   relaxation step in the layout of the paper's Table 1;
 * - `bench framebuffer` (Fig. 9): the flat solve at several R against a large R;
 * - `bench threshold` (Fig. 10): the hierarchical solve at decreasing thresholds against the flat
 *   solve, with the time of each in the same run.
 */
#include "Studies.h"

#include "CommandLine.h"
#include "Plot.h"

#include "HierarchicalSolver.h"
#include "SceneLibrary.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace globalcube
{
namespace cli
{
namespace
{
/// The scene of a study: --scene, --size (0: the scene's default).
Medium StudyScene(const Options& options, const char* scene, int size)
{
  const long long chosen = options.Integer("--size", size);
  if (chosen < 1 || chosen > 1024)
  {
    throw UsageError("--size must be between 1 and 1024");
  }
  try
  {
    return ToMedium(SceneLibrary::Make(options.String("--scene", scene), static_cast<int>(chosen)));
  }
  catch (const std::invalid_argument& error)
  {
    throw UsageError(error.what());
  }
}

SolverSettings StudySettings(const Options& options, int frameBufferSize, int levels)
{
  SolverSettings settings;
  settings.FrameBufferSize = static_cast<int>(options.Integer("--framebuffer", frameBufferSize));
  settings.HierarchyLevels = static_cast<int>(options.Integer("--levels", levels));
  settings.ConvergenceTolerance = options.Number("--tolerance", 1e-4);
  settings.NumberOfThreads = static_cast<int>(options.Integer("--threads", 0));
  settings.FinalGathers = static_cast<int>(options.Integer("--final-gathers", 2));
  if (settings.FinalGathers < 1 || settings.FinalGathers > 100 ||settings.FrameBufferSize < 1 || settings.FrameBufferSize > 1024 ||
    settings.HierarchyLevels < 0 || settings.NumberOfThreads < 0 ||
    !(settings.ConvergenceTolerance > 0.0 && settings.ConvergenceTolerance < 1.0))
  {
    throw UsageError("need 1 <= --framebuffer <= 1024, --levels >= 0, --threads >= 0, "
                     "1 <= --final-gathers <= 100 and --tolerance in (0, 1)");
  }
  return settings;
}

void SetThresholds(SolverSettings& settings, double threshold)
{
  settings.EmissionThreshold = threshold;
  settings.OpacityThreshold = threshold;
  settings.RadiosityThreshold = threshold;
}

std::size_t VoxelLeaves(const SolverResult& result)
{
  const std::vector<std::uint8_t>& leaves = result.Hierarchy.front().IsLeaf;
  return static_cast<std::size_t>(std::count(leaves.begin(), leaves.end(), std::uint8_t(1)));
}

} // namespace

int BenchTable1(const Options& options)
{
  const Medium medium = StudyScene(options, "lounge", 64);
  SolverSettings settings = StudySettings(options, 16, 2);
  SetThresholds(settings, options.Number("--threshold", 0.1));
  std::printf("bench table1: %s %d x %d x %d, %d channel(s), levels %d, R per level", 
    options.String("--scene", "lounge").c_str(), medium.GetExtent()[0], medium.GetExtent()[1],
    medium.GetExtent()[2], medium.GetNumberOfChannels(), settings.HierarchyLevels);
  for (int m = 0; m <= settings.HierarchyLevels; ++m)
  {
    std::printf(" %d", settings.GetLevelFrameBufferSize(m));
  }
  std::printf(", threshold %g, CPU backend\n", settings.RadiosityThreshold);
  std::fflush(stdout);
  double seconds = 0.0;
  const SolverResult result = TimedSolve(medium, settings, seconds);

  // The paper's layout: a row per relaxation step, a column per level (coarsest first).
  std::map<int, std::vector<const RelaxationStep*>> byLevel;
  for (const RelaxationStep& step : result.Steps)
  {
    byLevel[step.Level].push_back(&step);
  }
  std::size_t rows = 0;
  for (const auto& level : byLevel)
  {
    rows = std::max(rows, level.second.size());
  }
  std::printf("%6s", "step");
  for (auto level = byLevel.rbegin(); level != byLevel.rend(); ++level)
  {
    std::printf("   %-24s", ("level " + std::to_string(level->first)).c_str());
  }
  std::printf("\n");
  for (std::size_t row = 0; row < rows; ++row)
  {
    std::printf("%6zu", row + 1);
    for (auto level = byLevel.rbegin(); level != byLevel.rend(); ++level)
    {
      if (row < level->second.size())
      {
        const RelaxationStep& step = *level->second[row];
        std::printf("   %8zu elem %9.2f s   ", step.Elements, step.Seconds);
      }
      else
      {
        std::printf("   %-24s", "./.");
      }
    }
    std::printf("\n");
  }
  std::printf("total %.1f s for %d channel(s); %zu voxel leaves of %zu; converged %s\n", seconds,
    medium.GetNumberOfChannels(), VoxelLeaves(result), medium.GetNumberOfVoxels(),
    result.Converged ? "yes" : "no");

  std::ostringstream csv;
  csv << "level,step,elements,rays,seconds,max_update\n";
  std::vector<int> levels;
  std::vector<double> stepSeconds;
  std::vector<double> updates;
  for (const RelaxationStep& step : result.Steps)
  {
    csv << step.Level << "," << step.Step << "," << step.Elements << "," << step.Rays << ","
        << step.Seconds << "," << step.MaxUpdate << "\n";
    levels.push_back(step.Level);
    stepSeconds.push_back(step.Seconds);
    updates.push_back(step.MaxUpdate);
  }
  const Plot plot = ConvergencePlot(levels, stepSeconds, updates);
  WriteStudy(options, "table1", csv.str(), plot);
  return 0;
}

int BenchFrameBuffer(const Options& options)
{
  const Medium medium = StudyScene(options, "haze-block", 12);
  SolverSettings settings = StudySettings(options, 16, 0);
  settings.HierarchyLevels = 0;
  const std::vector<double> sizes = ParseNumbers(options, "--sizes", "2,4,8,16,32,64");
  const int reference = static_cast<int>(options.Integer("--reference", 128));
  if (reference < 1 || reference > 1024)
  {
    throw UsageError("--reference must be between 1 and 1024");
  }
  std::printf("bench framebuffer: %s %d^3, flat solve, error (eq. 35, relative 2-norm) against "
              "R = %d, CPU backend\n",
    options.String("--scene", "haze-block").c_str(), medium.GetExtent()[0], reference);
  std::fflush(stdout);
  settings.FrameBufferSize = reference;
  double referenceSeconds = 0.0;
  const SolverResult best = TimedSolve(medium, settings, referenceSeconds);
  std::printf("%6s %12s %16s %16s\n", "R", "seconds", "error Radiosity", "error G");
  std::printf("%6d %12.2f %16s %16s\n", reference, referenceSeconds, "(reference)", "");
  std::ostringstream csv;
  csv << "framebuffer,seconds,error_radiosity,error_incident_radiation\n";
  Plot plot;
  plot.Title = "Flat global cube: error against R = " + std::to_string(reference);
  plot.XLabel = "FrameBufferSize R";
  plot.YLabel = "relative 2-norm error";
  plot.LogX = true;
  plot.LogY = true;
  plot.Series = { { "Radiosity", {}, {} }, { "IncidentRadiation", {}, {} } };
  for (double size : sizes)
  {
    settings.FrameBufferSize = static_cast<int>(size);
    double seconds = 0.0;
    const SolverResult result = TimedSolve(medium, settings, seconds);
    const double radiosity = RelativeError(result.Radiosity, best.Radiosity);
    const double incident = RelativeError(result.IncidentRadiation, best.IncidentRadiation);
    std::printf("%6d %12.2f %16.4g %16.4g\n", settings.FrameBufferSize, seconds, radiosity,
      incident);
    std::fflush(stdout);
    csv << settings.FrameBufferSize << "," << seconds << "," << radiosity << "," << incident
        << "\n";
    plot.Series[0].X.push_back(size);
    plot.Series[0].Y.push_back(radiosity);
    plot.Series[1].X.push_back(size);
    plot.Series[1].Y.push_back(incident);
  }
  WriteStudy(options, "framebuffer", csv.str(), plot);
  return 0;
}

int BenchThreshold(const Options& options)
{
  const Medium medium = StudyScene(options, "lounge", 32);
  SolverSettings settings = StudySettings(options, 8, 2);
  const std::vector<double> thresholds =
    ParseNumbers(options, "--thresholds", "0.3,0.2,0.1,0.05,0.03");
  SolverSettings flatSettings = settings;
  flatSettings.HierarchyLevels = 0;
  std::printf("bench threshold: %s %d^3, %d channel(s), R = %d, levels %d, against the flat "
              "solve in the same run, CPU backend\n",
    options.String("--scene", "lounge").c_str(), medium.GetExtent()[0],
    medium.GetNumberOfChannels(), settings.FrameBufferSize, settings.HierarchyLevels);
  std::fflush(stdout);
  double flatSeconds = 0.0;
  const SolverResult flat = TimedSolve(medium, flatSettings, flatSeconds);
  std::printf("%10s %10s %10s %14s %16s %16s\n", "threshold", "seconds", "speed-up",
    "voxel leaves", "error Radiosity", "error G");
  std::printf("%10s %10.2f %10s %14zu %16s %16s\n", "flat", flatSeconds, "1.00x",
    medium.GetNumberOfVoxels(), "(reference)", "");
  std::ostringstream csv;
  csv << "threshold,seconds,speedup,voxel_leaves,error_radiosity,error_incident_radiation\n";
  csv << "flat," << flatSeconds << ",1," << medium.GetNumberOfVoxels() << ",0,0\n";
  Plot plot;
  plot.Title = "Hierarchical against flat global cube";
  plot.XLabel = "threshold (emission, opacity, radiosity)";
  plot.YLabel = "relative 2-norm error";
  plot.LogX = true;
  plot.LogY = true;
  plot.Series = { { "Radiosity", {}, {} }, { "IncidentRadiation", {}, {} } };
  for (double threshold : thresholds)
  {
    SetThresholds(settings, threshold);
    double seconds = 0.0;
    const SolverResult result = TimedSolve(medium, settings, seconds);
    const double radiosity = RelativeError(result.Radiosity, flat.Radiosity);
    const double incident = RelativeError(result.IncidentRadiation, flat.IncidentRadiation);
    std::printf("%10g %10.2f %9.2fx %14zu %16.4g %16.4g\n", threshold, seconds,
      flatSeconds / seconds, VoxelLeaves(result), radiosity, incident);
    std::fflush(stdout);
    csv << threshold << "," << seconds << "," << flatSeconds / seconds << ","
        << VoxelLeaves(result) << "," << radiosity << "," << incident << "\n";
    plot.Series[0].X.push_back(threshold);
    plot.Series[0].Y.push_back(std::max(radiosity, 1e-12));
    plot.Series[1].X.push_back(threshold);
    plot.Series[1].Y.push_back(std::max(incident, 1e-12));
  }
  WriteStudy(options, "threshold", csv.str(), plot);
  return 0;
}

} // namespace cli
} // namespace globalcube
