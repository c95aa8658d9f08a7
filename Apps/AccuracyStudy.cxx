// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube bench accuracy`: every setting that trades accuracy for time, run on the same scenes
 * in one run and scored against a high-accuracy reference, so that the accuracy presets
 * (AccuracyPresets.h) are chosen from measurements and docs/accuracy.md can quote their error and
 * cost. For each of --scenes (NAME:SIZE[:R]) the reference is solved first: the flat global cube at
 * R = --reference (or the scene's own R), tolerance 1e-6, Acceleration Auto. Then the settings of
 * --groups, each a row:
 * - framebuffer: the flat solve at each R of --framebuffers below the reference's, --tolerance;
 * - tolerance: the flat solve at R = --framebuffer to each of --tolerances;
 * - acceleration: the flat solve at R = --framebuffer to 1e-6 with each of --methods;
 * - hierarchy: each HierarchyLevels of --levels-list that the grid has, each RadiosityThreshold of
 *   --thresholds and each FinalGathers of --final-gathers, at R = --framebuffer, --tolerance;
 * - backend: the flat solve at R = 8, --tolerance, on the OpenGL backend (--device);
 * - preset: the four accuracy presets as ApplyAccuracy sets them for the scene.
 * A row scores its seconds (wall time; and the process's CPU seconds, which other jobs on a shared
 * machine do not inflate), the peak resident memory of the process during its run, and the RMS
 * (the paper's eq. 35) and the maximum relative error of G and of Radiosity against the reference,
 * the maximum over the entries whose reference is at least 1e-3 of the reference's largest (all
 * channels together). A row whose settings an earlier row of the scene ran reuses that run. The
 * rows that no other row of their scene beats in both seconds and RMS error of G (errors within 2%
 * of each other counting as equal) are the scene's Pareto front. --monte-carlo NAME:HISTORIES
 * measures how far the reference itself is from the Monte Carlo estimate of G (MonteCarlo.h) on
 * those scenes.
 */
#include "Studies.h"

#include "CommandLine.h"
#include "Plot.h"

#include "AccuracyPresets.h"
#include "HaarPyramid.h"
#include "MonteCarlo.h"
#include "SceneLibrary.h"
#include "vtkGlobalCubeOpenGLSweepBackend.h"

#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace globalcube
{
namespace cli
{
namespace
{
constexpr double ReferenceTolerance = 1e-6;
/// The tolerance of the acceleration rows: tight enough that the methods differ.
constexpr double AccelerationTolerance = 1e-6;
/// R of the backend row, the same as a framebuffer row so that the two compare.
constexpr int BackendFrameBufferSize = 8;
/// The maximum relative error counts the entries whose reference is at least this fraction of
/// the reference's largest.
constexpr double MaximumErrorFloor = 1e-3;
/// RMS errors of G within this fraction of each other count as equal on the Pareto front.
constexpr double ParetoErrorMargin = 0.02;
const char* const AllGroups = "framebuffer,tolerance,acceleration,hierarchy,backend,preset";

/// A comma-separated list of NAME:N[:M] (option @p name): the name and the numbers.
std::vector<std::pair<std::string, std::vector<long long>>> ParseNamedNumbers(
  const Options& options, const char* name, const char* fallback, std::size_t most)
{
  std::vector<std::pair<std::string, std::vector<long long>>> items;
  std::istringstream list(options.String(name, fallback));
  for (std::string item; std::getline(list, item, ',');)
  {
    std::istringstream fields(item);
    std::string field;
    std::getline(fields, field, ':');
    items.push_back({ field, {} });
    while (std::getline(fields, field, ':'))
    {
      char* end = nullptr;
      const long long value = std::strtoll(field.c_str(), &end, 10);
      if (field.empty() || *end != '\0' || value < 1)
      {
        items.back().second.clear();
        break;
      }
      items.back().second.push_back(value);
    }
    if (items.back().first.empty() || items.back().second.empty() ||
      items.back().second.size() > most)
    {
      throw UsageError(std::string(name) + " needs a comma-separated list of NAME:N" +
        (most > 1 ? "[:M]" : "") + " with whole numbers >= 1, not '" + item + "'");
    }
  }
  if (items.empty())
  {
    throw UsageError(std::string(name) + " needs at least one item");
  }
  return items;
}

/// One row of the study: a setting of a scene and its run.
struct Row
{
  std::string Setting;
  std::string Group;
  SolverSettings Settings;
  bool OpenGL = false;
  std::string SameAs; ///< the earlier row whose run this one reuses
  double Seconds = 0.0;
  double CpuSeconds = 0.0;
  double PeakMiB = 0.0;
  int Steps = 0;
  bool Converged = false;
  double RmsG = 0.0;
  double MaxG = 0.0;
  double RmsRadiosity = 0.0;
  double MaxRadiosity = 0.0;
  bool Pareto = false;
};

/// Whether two rows compute the same thing (the hierarchy's settings count only with levels).
bool SameRun(const Row& a, const Row& b)
{
  const SolverSettings& x = a.Settings;
  const SolverSettings& y = b.Settings;
  const bool same = a.OpenGL == b.OpenGL && x.FrameBufferSize == y.FrameBufferSize &&
    x.ConvergenceTolerance == y.ConvergenceTolerance &&
    x.MaximumIterations == y.MaximumIterations && x.Acceleration == y.Acceleration &&
    x.KrylovDimension == y.KrylovDimension && x.HierarchyLevels == y.HierarchyLevels;
  return same &&
    (x.HierarchyLevels == 0 ||
      (x.EmissionThreshold == y.EmissionThreshold && x.OpacityThreshold == y.OpacityThreshold &&
        x.RadiosityThreshold == y.RadiosityThreshold && x.FinalGathers == y.FinalGathers &&
        x.LevelFrameBufferSizes == y.LevelFrameBufferSizes));
}

std::string Format(const char* format, double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

/// The rows of --groups for @p medium (the reference row first), not yet run.
std::vector<Row> StudyRows(const Options& options, const Medium& medium, int referenceSize)
{
  SolverSettings base;
  base.NumberOfThreads = static_cast<int>(options.Integer("--threads", 0));
  base.FrameBufferSize = static_cast<int>(options.Integer("--framebuffer", 16));
  base.ConvergenceTolerance = options.Number("--tolerance", 1e-4);
  if (base.NumberOfThreads < 0 || base.FrameBufferSize < 1 || base.FrameBufferSize > 1024 ||
    !(base.ConvergenceTolerance > 0.0 && base.ConvergenceTolerance < 1.0))
  {
    throw UsageError("need 1 <= --framebuffer <= 1024, --threads >= 0 and --tolerance in (0, 1)");
  }
  std::vector<Row> rows;
  Row reference;
  reference.Setting = "reference R " + std::to_string(referenceSize);
  reference.Group = "reference";
  reference.Settings = base;
  reference.Settings.FrameBufferSize = referenceSize;
  reference.Settings.ConvergenceTolerance = ReferenceTolerance;
  rows.push_back(reference);
  const auto add = [&rows](const std::string& setting, const std::string& group,
                     const SolverSettings& settings, bool openGL)
  {
    Row row;
    row.Setting = setting;
    row.Group = group;
    row.Settings = settings;
    row.OpenGL = openGL;
    rows.push_back(row);
  };

  std::istringstream groups(options.String("--groups", AllGroups));
  for (std::string group; std::getline(groups, group, ',');)
  {
    if (group == "framebuffer")
    {
      for (double size : ParseNumbers(options, "--framebuffers", "2,4,8,16,32,64"))
      {
        SolverSettings settings = base;
        settings.FrameBufferSize = static_cast<int>(size);
        if (settings.FrameBufferSize >= 1 && settings.FrameBufferSize < referenceSize)
        {
          add("R " + std::to_string(settings.FrameBufferSize), group, settings, false);
        }
      }
    }
    else if (group == "tolerance")
    {
      for (double tolerance : ParseNumbers(options, "--tolerances", "1e-2,1e-3,1e-4,1e-5,1e-6"))
      {
        if (!(tolerance > 0.0 && tolerance < 1.0))
        {
          throw UsageError("--tolerances must be in (0, 1)");
        }
        SolverSettings settings = base;
        settings.ConvergenceTolerance = tolerance;
        add("tolerance " + Format("%g", tolerance), group, settings, false);
      }
    }
    else if (group == "acceleration")
    {
      for (const auto& method : ParseAccelerations(options, "jacobi,auto,diffusion"))
      {
        SolverSettings settings = base;
        settings.ConvergenceTolerance = AccelerationTolerance;
        settings.Acceleration = method.second;
        add("acceleration " + method.first, group, settings, false);
      }
    }
    else if (group == "hierarchy")
    {
      const int most = HaarPyramid::GetMaximumLevels(medium.GetExtent());
      for (double levels : ParseNumbers(options, "--levels-list", "1,2,3"))
      {
        for (double threshold : ParseNumbers(options, "--thresholds", "0.3,0.1,0.03"))
        {
          for (double gathers : ParseNumbers(options, "--final-gathers", "1,2"))
          {
            SolverSettings settings = base;
            settings.HierarchyLevels = static_cast<int>(levels);
            settings.RadiosityThreshold = threshold;
            settings.FinalGathers = static_cast<int>(gathers);
            if (settings.FinalGathers < 1 || settings.FinalGathers > 100)
            {
              throw UsageError("--final-gathers must be between 1 and 100");
            }
            if (settings.HierarchyLevels >= 1 && settings.HierarchyLevels <= most)
            {
              add("levels " + std::to_string(settings.HierarchyLevels) + " threshold " +
                  Format("%g", threshold) + " gathers " + std::to_string(settings.FinalGathers),
                group, settings, false);
            }
          }
        }
      }
    }
    else if (group == "backend")
    {
      SolverSettings settings = base;
      settings.FrameBufferSize = BackendFrameBufferSize;
      add("backend opengl R " + std::to_string(BackendFrameBufferSize), group, settings, true);
    }
    else if (group == "preset")
    {
      for (Accuracy accuracy :
        { Accuracy::Draft, Accuracy::Balanced, Accuracy::Precise, Accuracy::Reference })
      {
        add("preset " + GetChoiceToken(accuracy), group, ApplyAccuracy(accuracy, medium, base),
          false);
      }
    }
    else
    {
      throw UsageError("--groups takes " + std::string(AllGroups) + ", not '" + group + "'");
    }
  }
  return rows;
}

/**
 * Mark the rows that no other row beats: as fast or faster with an RMS error of G at most
 * ParetoErrorMargin larger (errors that close are the same for choosing a setting). The
 * reference and the rows that reuse its run have no error and no place on the front.
 */
void MarkPareto(std::vector<Row>& rows)
{
  const std::string& reference = rows.front().Setting;
  const auto scored = [&reference](const Row& row)
  { return row.Group != "reference" && row.SameAs != reference; };
  for (Row& row : rows)
  {
    row.Pareto = scored(row) &&
      std::none_of(rows.begin(), rows.end(),
        [&](const Row& other)
        {
          return scored(other) && other.Seconds <= row.Seconds &&
            other.RmsG <= (1.0 + ParetoErrorMargin) * row.RmsG &&
            (other.Seconds < row.Seconds || other.RmsG < row.RmsG);
        });
  }
}

/**
 * How far the reference's G is from the Monte Carlo estimate with @p histories histories, over
 * the voxels of finite extinction (the walk sees only the surface of an opaque voxel, the global
 * cube gives it the radiation at its faces).
 */
void CompareWithMonteCarlo(
  const Medium& medium, const SolverResult& reference, long long histories, int threads)
{
  MonteCarloSettings settings;
  settings.Histories = histories;
  settings.NumberOfThreads = threads;
  MonteCarloResult estimate;
  MonteCarlo(medium, settings).Solve(estimate);
  std::vector<float> cube;
  std::vector<float> walk;
  double noise = 0.0;
  double norm = 0.0;
  for (std::size_t n = 0; n < estimate.IncidentRadiation.size(); ++n)
  {
    if (std::isfinite(medium.Extinction[n]))
    {
      cube.push_back(reference.IncidentRadiation[n]);
      walk.push_back(static_cast<float>(estimate.IncidentRadiation[n]));
      noise += estimate.StandardError[n] * estimate.StandardError[n];
      norm += estimate.IncidentRadiation[n] * estimate.IncidentRadiation[n];
    }
  }
  std::printf("  Monte Carlo, %lld histories per channel (%.1f s), voxels of finite extinction: "
              "the reference's G differs from it by %.3g RMS, %.3g at most; its own standard "
              "error is %.3g RMS\n",
    histories, estimate.Seconds, RelativeError(cube, walk),
    MaximumRelativeError(cube, walk, MaximumErrorFloor),
    norm > 0.0 ? std::sqrt(noise / norm) : 0.0);
  std::fflush(stdout);
}

/// A scene of --scenes and its rows, the reference's first.
struct Scene
{
  std::string Name;
  Medium TheMedium;
  std::vector<Row> Rows;
};

void PrintRow(const Row& row)
{
  std::printf("  %-36s %9.2f %9.2f %6d %9.1f %10.3g %10.3g %10.3g %10.3g%s%s\n",
    row.Setting.c_str(), row.Seconds, row.CpuSeconds, row.Steps, row.PeakMiB, row.RmsG, row.MaxG,
    row.RmsRadiosity, row.MaxRadiosity, row.Converged ? "" : "  (not converged)",
    row.SameAs.empty() ? "" : ("  (the run of '" + row.SameAs + "')").c_str());
  std::fflush(stdout);
}

} // namespace

int BenchAccuracy(const Options& options)
{
  const long long referenceSize = options.Integer("--reference", 128);
  if (referenceSize < 1 || referenceSize > 1024)
  {
    throw UsageError("--reference must be between 1 and 1024");
  }
  const auto monteCarlo = options.Has("--monte-carlo")
    ? ParseNamedNumbers(options, "--monte-carlo", "", 1)
    : std::vector<std::pair<std::string, std::vector<long long>>>();
  // Every scene and its rows first, so that a bad option or an unusable OpenGL context fails
  // before the long runs.
  std::vector<Scene> scenes;
  vtkNew<vtkGlobalCubeOpenGLSweepBackend> projector;
  projector->SetDevice(static_cast<int>(options.Choose("--device", Device::Auto)));
  for (const auto& item :
    ParseNamedNumbers(options, "--scenes", "haze-block:8,wall:8,lounge:16:64", 2))
  {
    const long long size = item.second[0];
    const long long reference = item.second.size() > 1 ? item.second[1] : referenceSize;
    if (size > 1024 || reference > 1024)
    {
      throw UsageError("--scenes: sizes and R must be between 1 and 1024");
    }
    Scene scene;
    scene.Name = item.first;
    try
    {
      scene.TheMedium = ToMedium(SceneLibrary::Make(item.first, static_cast<int>(size)));
    }
    catch (const std::invalid_argument& error)
    {
      throw UsageError(error.what());
    }
    scene.Rows = StudyRows(options, scene.TheMedium, static_cast<int>(reference));
    for (const Row& row : scene.Rows)
    {
      const std::string unsupported = row.OpenGL
        ? projector->CheckSupport(scene.TheMedium.GetExtent(),
            scene.TheMedium.GetNumberOfChannels(), row.Settings.FrameBufferSize)
        : std::string();
      if (!unsupported.empty())
      {
        throw std::runtime_error("the backend row cannot run: " + unsupported);
      }
    }
    scenes.push_back(std::move(scene));
  }
  const SweepOperatorFactory openGL = [&projector](const SweepContext& context)
  { return projector->CreateSweep(context); };
  const bool peakPerRun = ResetPeakMemory();
  std::printf("bench accuracy: each setting against the flat solve at the reference R, tolerance "
              "%g, Acceleration Auto; RMS (eq. 35) and maximum relative error of G and Radiosity "
              "(the maximum where the reference is >= %g of its largest); peak resident MiB of the "
              "process %s (%.1f MiB before the runs); CPU backend unless the row says otherwise\n",
    ReferenceTolerance, MaximumErrorFloor, peakPerRun ? "during each run" : "since its start",
    PeakMemorySinceResetMiB());
  std::ostringstream csv;
  csv
    << "scene,size,channels,setting,group,backend,framebuffer,tolerance,acceleration,levels,"
       "radiosity_threshold,final_gathers,steps,converged,seconds,cpu_seconds,peak_mib,rms_error_g,"
       "max_error_g,rms_error_radiosity,max_error_radiosity,pareto,same_as\n";
  Plot plot;
  plot.Title = "Error against time (lines: the Pareto fronts)";
  plot.XLabel = "seconds";
  plot.YLabel = "RMS relative error of G";
  plot.LogX = true;
  plot.LogY = true;
  for (Scene& scene : scenes)
  {
    const Medium& medium = scene.TheMedium;
    const std::string label = scene.Name + " " + std::to_string(medium.GetExtent()[0]) + "^3";
    std::printf("%s, %d channel(s)\n", label.c_str(), medium.GetNumberOfChannels());
    std::printf("  %-36s %9s %9s %6s %9s %10s %10s %10s %10s\n", "setting", "seconds", "CPU s",
      "steps", "peak MiB", "RMS G", "max G", "RMS S", "max S");
    std::fflush(stdout);
    std::vector<Row>& rows = scene.Rows;
    SolverResult reference;
    for (std::size_t r = 0; r < rows.size(); ++r)
    {
      Row& row = rows[r];
      const auto earlier = std::find_if(
        rows.begin(), rows.begin() + r, [&row](const Row& other) { return SameRun(row, other); });
      if (earlier != rows.begin() + r)
      {
        Row reused = *earlier;
        reused.Setting = row.Setting;
        reused.Group = row.Group;
        reused.SameAs = earlier->SameAs.empty() ? earlier->Setting : earlier->SameAs;
        row = reused;
      }
      else
      {
        ResetPeakMemory();
        const double cpu = ProcessCpuSeconds();
        SolverResult result = TimedSolve(
          medium, row.Settings, row.Seconds, row.OpenGL ? openGL : SweepOperatorFactory());
        row.CpuSeconds = ProcessCpuSeconds() - cpu;
        row.PeakMiB = PeakMemorySinceResetMiB();
        row.Steps = static_cast<int>(result.Steps.size());
        row.Converged = result.Converged;
        if (r == 0)
        {
          reference = std::move(result);
        }
        else
        {
          row.RmsG = RelativeError(result.IncidentRadiation, reference.IncidentRadiation);
          row.MaxG = MaximumRelativeError(
            result.IncidentRadiation, reference.IncidentRadiation, MaximumErrorFloor);
          row.RmsRadiosity = RelativeError(result.Radiosity, reference.Radiosity);
          row.MaxRadiosity =
            MaximumRelativeError(result.Radiosity, reference.Radiosity, MaximumErrorFloor);
        }
      }
      PrintRow(row);
    }
    for (const auto& estimate : monteCarlo)
    {
      if (estimate.first == scene.Name)
      {
        CompareWithMonteCarlo(
          medium, reference, estimate.second[0], rows.front().Settings.NumberOfThreads);
      }
    }
    MarkPareto(rows);

    PlotSeries all{ label, {}, {}, true };
    std::vector<const Row*> front;
    for (const Row& row : rows)
    {
      const SolverSettings& settings = row.Settings;
      // The thresholds and the final gathers are the hierarchy's: empty for a flat solve.
      const bool hierarchical = settings.HierarchyLevels > 0;
      csv << scene.Name << "," << medium.GetExtent()[0] << "," << medium.GetNumberOfChannels()
          << "," << row.Setting << "," << row.Group << "," << (row.OpenGL ? "opengl" : "cpu") << ","
          << settings.FrameBufferSize << "," << settings.ConvergenceTolerance << ","
          << GetChoiceToken(settings.Acceleration) << "," << settings.HierarchyLevels << ","
          << (hierarchical ? Format("%g", settings.RadiosityThreshold) : "") << ","
          << (hierarchical ? std::to_string(settings.FinalGathers) : "") << "," << row.Steps << ","
          << (row.Converged ? 1 : 0) << "," << row.Seconds << "," << row.CpuSeconds << ","
          << row.PeakMiB << "," << row.RmsG << "," << row.MaxG << "," << row.RmsRadiosity << ","
          << row.MaxRadiosity << "," << (row.Pareto ? 1 : 0) << "," << row.SameAs << "\n";
      // A log axis shows no zero: the reference and the rows that are its run stay off the plot.
      if (row.RmsG > 0.0)
      {
        all.X.push_back(row.Seconds);
        all.Y.push_back(row.RmsG);
      }
      if (row.Pareto)
      {
        front.push_back(&row);
      }
    }
    std::sort(front.begin(), front.end(),
      [](const Row* a, const Row* b) { return a->Seconds < b->Seconds; });
    PlotSeries line{ label + " Pareto front", {}, {} };
    std::printf("  Pareto front (seconds, RMS G):");
    for (const Row* row : front)
    {
      std::printf(" %s (%.2f s, %.3g);", row->Setting.c_str(), row->Seconds, row->RmsG);
      line.X.push_back(row->Seconds);
      line.Y.push_back(row->RmsG);
    }
    std::printf("\n");
    std::fflush(stdout);
    plot.Series.push_back(all);
    plot.Series.push_back(line);
  }
  WriteStudy(options, "accuracy", csv.str(), plot);
  return 0;
}

} // namespace cli
} // namespace globalcube
