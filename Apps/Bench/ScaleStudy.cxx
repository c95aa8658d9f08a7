// SPDX-License-Identifier: BSD-3-Clause
/**
 * `bench scale`: the single-level and the multi-level gather (GatherPyramid.h) on haze-block and
 * the lounge as the grid grows: per relaxation step the seconds, rays and voxel steps (cells
 * counted as steps), the transport balance's backward pass, the peak memory; where both gathers
 * run at a size up to --compare-up-to, the error of G (eq. 35, and the largest relative error) of
 * full solves with the multi-level gather against the single-level one.
 */
#include "Studies.h"

#include "Measures.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"

#include <cmath>
#include <sstream>

namespace globalcube
{
namespace bench
{
namespace
{
struct ScaleOptions
{
  std::vector<std::string> Scenes = { "haze-block", "lounge" };
  std::vector<int> Sizes = { 32, 64 };
  int FrameBufferSize = defaults::FrameBufferSize;
  int Steps = 1;
  int GatherLevels = limits::MaximumGatherLevels;
  double GatherFootprint = defaults::GatherFootprint;
  /// The single-level gather only up to this size (it takes hours beyond).
  int SingleUpTo = 64;
  /// Full solves of both gathers, to compare G, up to this size.
  int CompareUpTo = 32;
  int Threads = 0;
  ReportFiles Report;
};

/// A scene at a size.
struct Case
{
  std::string Scene;
  int Size = 0;
};

struct ScaleRow
{
  std::string Scene;
  int Size = 0;
  std::string Gather; ///< "single" or "multi"
  double Seconds = 0.0;
  double Rays = 0.0;
  double VoxelSteps = 0.0;
  double BalanceSeconds = 0.0;
  double PeakMiB = 0.0;
  double ErrorRms = NAN; ///< of G against the single-level gather's (multi rows)
  double ErrorMax = NAN;
};

class ScaleStudy : public Study<ScaleOptions, Case, ScaleRow>
{
public:
  explicit ScaleStudy(const ScaleOptions& options)
    : Study(options)
  {
  }

  std::vector<Case> Plan() override
  {
    std::vector<Case> plan;
    for (const std::string& scene : this->Options.Scenes)
    {
      for (int size : this->Options.Sizes)
      {
        plan.push_back({ scene, size });
      }
    }
    return plan;
  }

  std::string Describe() const override
  {
    std::ostringstream text;
    text << "bench scale: R = " << this->Options.FrameBufferSize << ", " << this->Options.Steps
         << " Jacobi step(s) per case and gather, the direct light off; multi-level: "
         << this->Options.GatherLevels << " levels at most, footprint "
         << this->Options.GatherFootprint << "; single-level up to " << this->Options.SingleUpTo
         << "^3; G compared (full solves) up to " << this->Options.CompareUpTo
         << "^3; CPU backend, " << CpuThreads(this->Options.Threads) << " thread(s)";
    return text.str();
  }

  void Measure(const Case& setting, std::vector<ScaleRow>& rows) override
  {
    const Medium medium = MakeScene(setting.Scene, setting.Size);
    const bool single = setting.Size <= this->Options.SingleUpTo;
    if (single)
    {
      rows.push_back(this->MeasureSteps(medium, setting, 1));
    }
    ScaleRow multi = this->MeasureSteps(medium, setting, this->Options.GatherLevels);
    if (single && setting.Size <= this->Options.CompareUpTo)
    {
      SolverSettings settings = this->Settings(1);
      settings.MaximumIterations = defaults::MaximumIterations;
      settings.ConvergenceTolerance = defaults::ConvergenceTolerance;
      settings.Acceleration = SolverSettings::AccelerationType::Auto;
      double seconds = 0.0;
      const SolverResult reference = TimedSolve(medium, settings, seconds);
      settings.GatherLevels = this->Options.GatherLevels;
      const SolverResult result = TimedSolve(medium, settings, seconds);
      multi.ErrorRms = RelativeError(result.IncidentRadiation, reference.IncidentRadiation);
      multi.ErrorMax =
        MaximumRelativeError(result.IncidentRadiation, reference.IncidentRadiation, 0.01);
    }
    rows.push_back(multi);
  }

  std::vector<Column<ScaleRow>> Columns() const override
  {
    const auto perRay = [](const ScaleRow& row) { return row.VoxelSteps / row.Rays; };
    return {
      { "scene", [](const ScaleRow& row) { return vtkVariant(row.Scene); } },
      { "size", [](const ScaleRow& row) { return vtkVariant(row.Size); } },
      { "gather", [](const ScaleRow& row) { return vtkVariant(row.Gather); } },
      { "seconds_per_step", [](const ScaleRow& row) { return vtkVariant(row.Seconds); } },
      { "rays_per_step", [](const ScaleRow& row) { return vtkVariant(row.Rays); } },
      { "steps_per_ray", [perRay](const ScaleRow& row) { return vtkVariant(perRay(row)); } },
      { "rays_per_second", [](const ScaleRow& row) { return vtkVariant(row.Rays / row.Seconds); } },
      { "balance_seconds", [](const ScaleRow& row) { return vtkVariant(row.BalanceSeconds); } },
      { "peak_mib", [](const ScaleRow& row) { return vtkVariant(row.PeakMiB); } },
      { "g_error_rms", [](const ScaleRow& row) { return vtkVariant(row.ErrorRms); } },
      { "g_error_max", [](const ScaleRow& row) { return vtkVariant(row.ErrorMax); } },
    };
  }

  Plot Draw(const std::vector<ScaleRow>& rows) const override
  {
    Plot plot("The single-level and the multi-level gather", "voxels along each axis",
      "seconds per relaxation step", Plot::Axes::LogLog);
    for (const ScaleRow& row : rows)
    {
      const std::string name = row.Scene + ", " + row.Gather + "-level";
      auto series = std::find_if(plot.Series.begin(), plot.Series.end(),
        [&](const PlotSeries& s) { return s.Name == name; });
      if (series == plot.Series.end())
      {
        plot.Series.push_back({ name, {}, {} });
        series = plot.Series.end() - 1;
      }
      series->X.push_back(row.Size);
      series->Y.push_back(row.Seconds);
    }
    return plot;
  }

private:
  /// Exactly Options.Steps Jacobi sweeps with @p gatherLevels levels.
  SolverSettings Settings(int gatherLevels) const
  {
    SolverSettings settings;
    settings.FrameBufferSize = this->Options.FrameBufferSize;
    settings.MaximumIterations = this->Options.Steps;
    settings.NumberOfThreads = this->Options.Threads;
    settings.ConvergenceTolerance = 1e-30;
    settings.Acceleration = SolverSettings::AccelerationType::Jacobi;
    settings.DirectLight = SolverSettings::DirectLightingType::Off;
    settings.GatherLevels = gatherLevels;
    settings.GatherFootprint = this->Options.GatherFootprint;
    return settings;
  }

  ScaleRow MeasureSteps(const Medium& medium, const Case& setting, int gatherLevels) const
  {
    ScaleRow row;
    row.Scene = setting.Scene;
    row.Size = setting.Size;
    row.Gather = gatherLevels > 1 ? "multi" : "single";
    ResetPeakMemory();
    double seconds = 0.0;
    const SolverResult result = TimedSolve(medium, this->Settings(gatherLevels), seconds);
    row.PeakMiB = PeakMemorySinceResetMiB();
    for (const RelaxationStep& step : result.Setup)
    {
      row.BalanceSeconds += step.Type == RelaxationStep::Kind::Balance ? step.Seconds : 0.0;
    }
    for (const RelaxationStep& step : result.Steps)
    {
      row.Seconds += step.Seconds;
      row.Rays += static_cast<double>(step.Rays);
      row.VoxelSteps += step.VoxelSteps;
    }
    const double count = static_cast<double>(std::max<std::size_t>(1, result.Steps.size()));
    row.Seconds /= count;
    row.Rays /= count;
    row.VoxelSteps /= count;
    return row;
  }
};
} // namespace

void AddScaleStudy(CLI::App& program)
{
  auto options = std::make_shared<ScaleOptions>();
  CLI::App* command = AddStudy<ScaleStudy>(program, "scale",
    "The single-level and the multi-level gather as the grid grows: seconds, rays and steps per "
    "relaxation step, the transport balance, peak memory, and the multi-level gather's error of G.",
    options, options->Report);
  cli::AddOption(*command, "--scenes", options->Scenes, "scenes of the library");
  AddGridSizesOption(*command, options->Sizes);
  AddFrameBufferOption(*command, "--framebuffer", options->FrameBufferSize, "R");
  cli::AddOption(*command, "--steps", options->Steps, "Jacobi steps per case and gather")
    ->check(cli::AtLeast(1));
  cli::AddOption(
    *command, "--gather-levels", options->GatherLevels, "the multi-level gather's levels at most")
    ->check(cli::Between(2, limits::MaximumGatherLevels));
  cli::AddOption(
    *command, "--gather-footprint", options->GatherFootprint, "the multi-level gather's footprint")
    ->check(cli::Between(limits::MinimumGatherFootprint, limits::MaximumGatherFootprint));
  cli::AddOption(*command, "--single-up-to", options->SingleUpTo,
    "the largest size the single-level gather runs at")
    ->check(cli::AtLeast(1));
  cli::AddOption(*command, "--compare-up-to", options->CompareUpTo,
    "the largest size whose G is compared by full solves")
    ->check(cli::AtLeast(0));
  AddThreadsOption(*command, options->Threads);
}

} // namespace bench
} // namespace globalcube
