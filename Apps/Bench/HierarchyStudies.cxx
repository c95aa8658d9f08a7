// SPDX-License-Identifier: BSD-3-Clause
/**
 * The paper's studies of the hierarchy (its results section), on the CPU backend:
 * - `bench table1`: the hierarchical solve of a scene, a row per relaxation step with its level,
 *   elements and seconds (the paper's Table 1);
 * - `bench framebuffer` (Fig. 9): the flat solve at several R against a large R;
 * - `bench threshold` (Fig. 10): the hierarchical solve at decreasing thresholds against the flat
 *   solve, with the time of each in the same run.
 */
#include "Studies.h"

#include "Measures.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>

namespace globalcube
{
namespace bench
{
namespace
{
/// What the three studies take: the scene and the solver's settings.
struct HierarchyOptions
{
  SceneChoice Scene;
  SolverSettings Settings;
  ReportFiles Report;
};

/// --scene, --size, --tolerance, --threads, and --framebuffer, --levels and --final-gathers
/// where @p hierarchical, into @p options (whose values are the defaults).
void AddHierarchyOptions(CLI::App& command, HierarchyOptions& options, bool hierarchical)
{
  AddSceneOptions(command, options.Scene);
  SolverSettings& settings = options.Settings;
  if (hierarchical)
  {
    AddFrameBufferOption(command, "--framebuffer", settings.FrameBufferSize, "R at the voxels");
    cli::AddOption(command, "--levels", settings.HierarchyLevels, "hierarchy levels")
      ->check(cli::AtLeast(1));
    cli::AddOption(command, "--final-gathers", settings.FinalGathers, "final gathers")
      ->check(cli::Between(limits::MinimumFinalGathers, limits::MaximumFinalGathers));
  }
  AddToleranceOption(command, settings.ConvergenceTolerance);
  AddThreadsOption(command, settings.NumberOfThreads);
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

/// A log-log plot of the errors of Radiosity and G against @p x.
Plot ErrorPlot(const std::string& title, const std::string& x)
{
  Plot plot(title, x, "relative 2-norm error", Plot::Axes::LogLog);
  plot.Series = { { "Radiosity", {}, {} }, { "IncidentRadiation", {}, {} } };
  return plot;
}

/// The errors (eq. 35) of a solve against the study's reference; none for the reference itself.
struct Errors
{
  bool Measured = false;
  double Radiosity = 0.0;
  double IncidentRadiation = 0.0;

  Errors() = default;
  Errors(const SolverResult& result, const SolverResult& reference)
    : Measured(true)
    , Radiosity(RelativeError(result.Radiosity, reference.Radiosity))
    , IncidentRadiation(RelativeError(result.IncidentRadiation, reference.IncidentRadiation))
  {
  }
  vtkVariant OfRadiosity() const
  {
    return this->Measured ? vtkVariant(this->Radiosity) : vtkVariant();
  }
  vtkVariant OfIncidentRadiation() const
  {
    return this->Measured ? vtkVariant(this->IncidentRadiation) : vtkVariant();
  }
  /// Add the errors at @p x to the plot of ErrorPlot (a log axis shows no zero).
  void Draw(Plot& plot, double x) const
  {
    if (this->Measured)
    {
      plot.Series[0].X.push_back(x);
      plot.Series[0].Y.push_back(std::max(this->Radiosity, 1e-12));
      plot.Series[1].X.push_back(x);
      plot.Series[1].Y.push_back(std::max(this->IncidentRadiation, 1e-12));
    }
  }
};

/// A study of one scene (--scene, --size) with its settings planned as they are given.
template <typename Setting, typename Row>
class SceneStudy : public Study<HierarchyOptions, Setting, Row>
{
public:
  SceneStudy(const HierarchyOptions& options, std::vector<Setting> plan)
    : Study<HierarchyOptions, Setting, Row>(options)
    , Planned(std::move(plan))
  {
  }

  std::vector<Setting> Plan() override
  {
    this->TheMedium = MakeScene(this->Options.Scene.Name, this->Options.Scene.Size);
    return this->Planned;
  }

protected:
  /// The scene as the description names it: "lounge 32^3, 3 channel(s)".
  std::string SceneName() const
  {
    std::ostringstream text;
    text << this->Options.Scene.Name << " " << this->TheMedium.GetExtent()[0] << "^3, "
         << this->TheMedium.GetNumberOfChannels() << " channel(s)";
    return text.str();
  }

  Medium TheMedium;

private:
  std::vector<Setting> Planned;
};

/// @p first, then @p rest.
template <typename T>
std::vector<T> FirstThen(T first, const std::vector<T>& rest)
{
  std::vector<T> all = { first };
  all.insert(all.end(), rest.begin(), rest.end());
  return all;
}

class Table1Study : public SceneStudy<SolverSettings, RelaxationStep>
{
public:
  explicit Table1Study(const HierarchyOptions& options)
    : SceneStudy(options, { options.Settings })
  {
  }

  std::string Describe() const override
  {
    const SolverSettings& settings = this->Options.Settings;
    std::ostringstream text;
    text << "bench table1: " << this->SceneName() << ", levels " << settings.HierarchyLevels
         << ", R per level";
    for (int m = 0; m <= settings.HierarchyLevels; ++m)
    {
      text << " " << settings.GetLevelFrameBufferSize(m);
    }
    text << ", threshold " << settings.RadiosityThreshold << ", " << settings.FinalGathers
         << " final gather(s), CPU backend; a row per relaxation step";
    return text.str();
  }

  void Measure(const SolverSettings& settings, std::vector<RelaxationStep>& rows) override
  {
    double seconds = 0.0;
    const SolverResult result = TimedSolve(this->TheMedium, settings, seconds);
    rows.insert(rows.end(), result.Steps.begin(), result.Steps.end());
    std::cout << "total " << seconds << " s for " << this->TheMedium.GetNumberOfChannels()
              << " channel(s); " << VoxelLeaves(result) << " voxel leaves of "
              << this->TheMedium.GetNumberOfVoxels() << "; converged "
              << (result.Converged ? "yes" : "no") << std::endl;
  }

  std::vector<Column<RelaxationStep>> Columns() const override
  {
    using Step = RelaxationStep;
    return {
      { "level", [](const Step& step) { return vtkVariant(step.Level); } },
      { "step", [](const Step& step) { return vtkVariant(step.Step); } },
      { "elements", [](const Step& step) { return vtkVariant(step.Elements); } },
      { "rays", [](const Step& step) { return vtkVariant(step.Rays); } },
      { "seconds", [](const Step& step) { return vtkVariant(step.Seconds); } },
      { "max_update", [](const Step& step) { return vtkVariant(step.MaxUpdate); } },
    };
  }

  Plot Draw(const std::vector<RelaxationStep>& rows) const override
  {
    std::vector<int> levels;
    std::vector<double> seconds;
    std::vector<double> updates;
    for (const RelaxationStep& step : rows)
    {
      levels.push_back(step.Level);
      seconds.push_back(step.Seconds);
      updates.push_back(step.MaxUpdate);
    }
    return cli::ConvergencePlot(levels, seconds, updates);
  }
};

struct FrameBufferOptions
{
  HierarchyOptions Study;
  std::vector<int> Sizes = { 2, 4, 8, 16, 32, 64 };
  int Reference = 128;
};

struct FrameBufferRow
{
  int FrameBufferSize = 0;
  double Seconds = 0.0;
  Errors Error;
};

/// The flat solve at each R of --sizes against R = --reference (the first setting).
class FrameBufferStudy : public SceneStudy<int, FrameBufferRow>
{
public:
  explicit FrameBufferStudy(const FrameBufferOptions& options)
    : SceneStudy(options.Study, FirstThen(options.Reference, options.Sizes))
    , ReferenceSize(options.Reference)
  {
  }

  std::string Describe() const override
  {
    std::ostringstream text;
    text << "bench framebuffer: " << this->SceneName()
         << ", flat solve, error (eq. 35, relative 2-norm) against R = " << this->ReferenceSize
         << " (the first row), CPU backend";
    return text.str();
  }

  void Measure(const int& size, std::vector<FrameBufferRow>& rows) override
  {
    SolverSettings settings = this->Options.Settings;
    settings.HierarchyLevels = 0;
    settings.FrameBufferSize = size;
    FrameBufferRow row;
    row.FrameBufferSize = size;
    SolverResult result = TimedSolve(this->TheMedium, settings, row.Seconds);
    if (rows.empty())
    {
      this->Reference = std::move(result);
    }
    else
    {
      row.Error = Errors(result, this->Reference);
    }
    rows.push_back(row);
  }

  std::vector<Column<FrameBufferRow>> Columns() const override
  {
    using Row = FrameBufferRow;
    return {
      { "framebuffer", [](const Row& row) { return vtkVariant(row.FrameBufferSize); } },
      { "seconds", [](const Row& row) { return vtkVariant(row.Seconds); } },
      { "error_radiosity", [](const Row& row) { return row.Error.OfRadiosity(); } },
      { "error_incident_radiation",
        [](const Row& row) { return row.Error.OfIncidentRadiation(); } },
    };
  }

  Plot Draw(const std::vector<FrameBufferRow>& rows) const override
  {
    Plot plot =
      ErrorPlot("Flat global cube: error against R = " + std::to_string(this->ReferenceSize),
        "FrameBufferSize R");
    for (const FrameBufferRow& row : rows)
    {
      row.Error.Draw(plot, row.FrameBufferSize);
    }
    return plot;
  }

private:
  int ReferenceSize;
  SolverResult Reference;
};

struct ThresholdOptions
{
  HierarchyOptions Study;
  std::vector<double> Thresholds = { 0.3, 0.2, 0.1, 0.05, 0.03 };
};

struct ThresholdRow
{
  double Threshold = 0.0; ///< 0: the flat solve
  double Seconds = 0.0;
  double Speedup = 1.0;
  std::size_t VoxelLeaves = 0;
  Errors Error;
};

/// The flat solve (the first setting, threshold 0), then the hierarchy at each threshold.
class ThresholdStudy : public SceneStudy<double, ThresholdRow>
{
public:
  explicit ThresholdStudy(const ThresholdOptions& options)
    : SceneStudy(options.Study, FirstThen(0.0, options.Thresholds))
  {
  }

  std::string Describe() const override
  {
    const SolverSettings& settings = this->Options.Settings;
    std::ostringstream text;
    text << "bench threshold: " << this->SceneName() << ", R = " << settings.FrameBufferSize
         << ", levels " << settings.HierarchyLevels << ", " << settings.FinalGathers
         << " final gather(s), against the flat solve in the same run (the first row), CPU "
            "backend";
    return text.str();
  }

  void Measure(const double& threshold, std::vector<ThresholdRow>& rows) override
  {
    SolverSettings settings = this->Options.Settings;
    ThresholdRow row;
    row.Threshold = threshold;
    if (rows.empty())
    {
      settings.HierarchyLevels = 0;
      this->Flat = TimedSolve(this->TheMedium, settings, row.Seconds);
      row.VoxelLeaves = this->TheMedium.GetNumberOfVoxels();
    }
    else
    {
      SetThresholds(settings, threshold);
      const SolverResult result = TimedSolve(this->TheMedium, settings, row.Seconds);
      row.Speedup = rows.front().Seconds / row.Seconds;
      row.VoxelLeaves = VoxelLeaves(result);
      row.Error = Errors(result, this->Flat);
    }
    rows.push_back(row);
  }

  std::vector<Column<ThresholdRow>> Columns() const override
  {
    using Row = ThresholdRow;
    return {
      { "threshold",
        [](const Row& row)
        { return row.Error.Measured ? vtkVariant(row.Threshold) : vtkVariant("flat"); } },
      { "seconds", [](const Row& row) { return vtkVariant(row.Seconds); } },
      { "speedup", [](const Row& row) { return vtkVariant(row.Speedup); } },
      { "voxel_leaves", [](const Row& row) { return vtkVariant(row.VoxelLeaves); } },
      { "error_radiosity", [](const Row& row) { return row.Error.OfRadiosity(); } },
      { "error_incident_radiation",
        [](const Row& row) { return row.Error.OfIncidentRadiation(); } },
    };
  }

  Plot Draw(const std::vector<ThresholdRow>& rows) const override
  {
    Plot plot = ErrorPlot(
      "Hierarchical against flat global cube", "threshold (emission, opacity, radiosity)");
    for (const ThresholdRow& row : rows)
    {
      row.Error.Draw(plot, row.Threshold);
    }
    return plot;
  }

private:
  SolverResult Flat;
};

/// The defaults of a study of @p scene at @p size, R = @p frameBufferSize, @p levels levels.
HierarchyOptions Defaults(const char* scene, int size, int frameBufferSize, int levels)
{
  HierarchyOptions options;
  options.Scene = { scene, size };
  options.Settings.FrameBufferSize = frameBufferSize;
  options.Settings.HierarchyLevels = levels;
  return options;
}
} // namespace

void AddHierarchyStudies(CLI::App& program)
{
  auto table1 = std::make_shared<HierarchyOptions>(Defaults("lounge", 64, 16, 2));
  SetThresholds(table1->Settings, 0.1);
  CLI::App* table1Command = AddStudy<Table1Study>(program, "table1",
    "The hierarchical solve of a scene, a row per relaxation step: the paper's Table 1.", table1,
    table1->Report);
  AddHierarchyOptions(*table1Command, *table1, true);
  table1Command
    ->add_option_function<double>(
      "--threshold",
      [table1](const double& threshold) { SetThresholds(table1->Settings, threshold); },
      "the oracles' thresholds (emission, opacity, radiosity)")
    ->default_str("0.1")
    ->check(cli::NumberOf<double>())
    ->check(cli::AtLeast(0));

  auto framebuffer = std::make_shared<FrameBufferOptions>();
  framebuffer->Study = Defaults("haze-block", 12, 16, 0);
  CLI::App* framebufferCommand = AddStudy<FrameBufferStudy>(program, "framebuffer",
    "The flat solve at several R against a large R: the paper's Fig. 9.", framebuffer,
    framebuffer->Study.Report);
  AddHierarchyOptions(*framebufferCommand, framebuffer->Study, false);
  cli::AddOption(*framebufferCommand, "--sizes", framebuffer->Sizes, "the R of the rows")
    ->check(cli::Between(limits::MinimumFrameBufferSize, limits::MaximumFrameBufferSize));
  AddFrameBufferOption(
    *framebufferCommand, "--reference", framebuffer->Reference, "the R of the reference");

  auto threshold = std::make_shared<ThresholdOptions>();
  threshold->Study = Defaults("lounge", 32, 8, 2);
  CLI::App* thresholdCommand = AddStudy<ThresholdStudy>(program, "threshold",
    "The hierarchical solve at decreasing thresholds against the flat solve: the paper's "
    "Fig. 10.",
    threshold, threshold->Study.Report);
  AddHierarchyOptions(*thresholdCommand, threshold->Study, true);
  cli::AddOption(
    *thresholdCommand, "--thresholds", threshold->Thresholds, "the oracles' thresholds, a row each")
    ->check(cli::AtLeast(0));
}

} // namespace bench
} // namespace globalcube
