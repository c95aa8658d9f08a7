// SPDX-License-Identifier: BSD-3-Clause
/**
 * `bench scale`: the single-level and the multi-level gather (GatherPyramid.h) on haze-block and
 * the lounge as the grid grows: per relaxation step the seconds, rays and voxel steps (cells
 * counted as steps), the transport balance's backward pass, the peak memory; where both gathers
 * run at a size up to --compare-up-to, the error of G (eq. 35, and the largest relative error) of
 * full solves with the multi-level gather against the single-level one. Beyond --sample-above the
 * multi-level gather's rays are walked from a sample of receivers only (a sweep over every voxel
 * would take hours): its steps per ray and rays per second, no sweep time.
 */
#include "Studies.h"

#include "Measures.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"
#include "CubeTables.h"
#include "GatherPyramid.h"
#include "MultiLevelRay.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <chrono>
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
  /// Beyond this size the multi-level gather's rays from SampledReceivers receivers only.
  int SampleAbove = 64;
  int SampledReceivers = 512;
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
  double Rays = 0.0; ///< of a sweep over every voxel
  double StepsPerRay = 0.0;
  double BalanceSeconds = 0.0;
  double PeakMiB = 0.0;
  double ErrorRms = NAN; ///< of G against the single-level gather's (multi rows)
  double ErrorMax = NAN;
  /// Receivers whose rays the row walked: every voxel, or the sample (no sweep timed).
  double Receivers = 0.0;
  double RaysPerSecond = 0.0;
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
         << "^3; G compared (full solves) up to " << this->Options.CompareUpTo << "^3; beyond "
         << this->Options.SampleAbove << "^3 the multi-level rays of "
         << this->Options.SampledReceivers << " receivers; CPU backend, "
         << CpuThreads(this->Options.Threads) << " thread(s)";
    return text.str();
  }

  void Measure(const Case& setting, std::vector<ScaleRow>& rows) override
  {
    const Medium medium = MakeScene(setting.Scene, setting.Size);
    if (setting.Size > this->Options.SampleAbove)
    {
      rows.push_back(this->SampleSteps(medium, setting));
      return;
    }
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
    return {
      { "scene", [](const ScaleRow& row) { return vtkVariant(row.Scene); } },
      { "size", [](const ScaleRow& row) { return vtkVariant(row.Size); } },
      { "gather", [](const ScaleRow& row) { return vtkVariant(row.Gather); } },
      { "seconds_per_step", [](const ScaleRow& row) { return vtkVariant(row.Seconds); } },
      { "rays_per_step", [](const ScaleRow& row) { return vtkVariant(row.Rays); } },
      { "steps_per_ray", [](const ScaleRow& row) { return vtkVariant(row.StepsPerRay); } },
      { "receivers", [](const ScaleRow& row) { return vtkVariant(row.Receivers); } },
      { "rays_per_second", [](const ScaleRow& row) { return vtkVariant(row.RaysPerSecond); } },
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
      if (std::isnan(row.Seconds))
      {
        continue; // a sample of rays, no sweep
      }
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
    double steps = 0.0;
    for (const RelaxationStep& step : result.Steps)
    {
      row.Seconds += step.Seconds;
      row.Rays += static_cast<double>(step.Rays);
      steps += step.VoxelSteps;
    }
    row.StepsPerRay = steps / row.Rays;
    const double count = static_cast<double>(std::max<std::size_t>(1, result.Steps.size()));
    row.Seconds /= count;
    row.Rays /= count;
    row.Receivers = static_cast<double>(medium.GetNumberOfVoxels());
    row.RaysPerSecond = row.Rays / row.Seconds;
    return row;
  }

  /**
   * The multi-level gather's rays of every pixel from Options.SampledReceivers receivers spread
   * evenly over the grid, composited from faces of radiance 1 as a sweep composites them: steps
   * per ray, rays per second, and the peak memory of the pyramid, its radiances and the faces. No
   * transport balance and no cell update: the row has no sweep time.
   */
  ScaleRow SampleSteps(const Medium& medium, const Case& setting) const
  {
    ScaleRow row;
    row.Scene = setting.Scene;
    row.Size = setting.Size;
    row.Gather = "multi";
    row.Seconds = NAN;
    row.BalanceSeconds = NAN;
    ResetPeakMemory();
    const int resolution = this->Options.FrameBufferSize;
    const CubeTables tables(resolution, medium.GetSpacing(), medium.GetExtent());
    GatherSchedule schedule;
    schedule.Levels = this->Options.GatherLevels;
    schedule.Footprint = this->Options.GatherFootprint;
    const GatherPyramid pyramid(medium, resolution, schedule);
    const std::vector<float> faces(
      medium.GetNumberOfVoxels() * FaceCount * medium.GetNumberOfChannels(), 1.0f);
    GatherPyramid::Radiance radiance;
    pyramid.Show(faces.data(), radiance);
    std::vector<PixelWalk> walks;
    for (const CubePixel& pixel : tables.GetPixels())
    {
      walks.push_back(MakePixelWalk(pixel, medium.GetExtent()));
    }
    const std::size_t voxels = medium.GetNumberOfVoxels();
    const std::size_t count =
      std::min(voxels, static_cast<std::size_t>(this->Options.SampledReceivers));
    const auto start = std::chrono::steady_clock::now();
    const double steps = medium.GetNumberOfChannels() == 3
      ? WalkSample<3>(medium, tables, walks, pyramid, radiance, faces, count)
      : WalkSample<1>(medium, tables, walks, pyramid, radiance, faces, count);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    row.PeakMiB = PeakMemorySinceResetMiB();
    const double rays = static_cast<double>(count) * tables.GetNumberOfPixels();
    row.Receivers = static_cast<double>(count);
    row.Rays = static_cast<double>(voxels) * tables.GetNumberOfPixels();
    row.StepsPerRay = steps / rays;
    row.RaysPerSecond = rays / seconds;
    return row;
  }

  /// The steps of the rays of every pixel from @p count receivers spread evenly over the voxels.
  template <int Channels>
  double WalkSample(const Medium& medium, const CubeTables& tables,
    const std::vector<PixelWalk>& walks, const GatherPyramid& pyramid,
    const GatherPyramid::Radiance& radiance, const std::vector<float>& faces,
    std::size_t count) const
  {
    const std::size_t voxels = medium.GetNumberOfVoxels();
    const std::array<int, 3>& extent = medium.GetExtent();
    const CoarseView view = { &pyramid, &radiance };
    vtkSMPThreadLocal<double> steps(0.0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(count),
      [&](vtkIdType begin, vtkIdType end)
      {
        double& local = steps.Local();
        RayResult<Channels> ray;
        for (vtkIdType i = begin; i < end; ++i)
        {
          const std::size_t n = static_cast<std::size_t>((i + 0.5) * voxels / count);
          const std::array<int, 3> ijk = medium.Coordinates(n);
          for (int k = 0; k < tables.GetNumberOfPixels(); ++k)
          {
            CompositeMultiLevelRay<Channels>(tables, k, walks[k], ijk, extent, n,
              medium.Extinction.data(), faces.data(), view, ray);
            local += static_cast<double>(ray.Steps);
          }
        }
      });
    double total = 0.0;
    for (double value : steps)
    {
      total += value;
    }
    return total;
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
  cli::AddOption(*command, "--sample-above", options->SampleAbove,
    "beyond this size, the multi-level rays of a sample of receivers only")
    ->check(cli::AtLeast(1));
  cli::AddOption(
    *command, "--sampled-receivers", options->SampledReceivers, "receivers of the sample")
    ->check(cli::AtLeast(1));
  AddThreadsOption(*command, options->Threads);
}

} // namespace bench
} // namespace globalcube
