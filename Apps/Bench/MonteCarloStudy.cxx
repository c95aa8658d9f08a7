// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube-bench montecarlo`: the global cube against the Monte Carlo walk of the same voxel
 * medium (MonteCarlo.h), the method a user would otherwise run, in one run. For each scene of
 * --scenes (NAME[:PARAMETER=VALUE...]) at each of --sizes:
 * - a truth row: a walk of --truth-histories per voxel and channel (seed 1), its seconds and its
 *   own statistical error;
 * - a row for each accuracy preset of --presets (custom: the defaults), solved on the CPU backend
 *   (what Backend Auto runs on the software renderer): its wall and CPU seconds, its RMS error of
 *   G against the truth with the truth's error taken out (MeasureAgainstWalk), and the walk's time
 *   to the same error with the ratio of the two;
 * - a monte-carlo row: the walk's time to --target, against the fastest preset within it (no
 *   time where the target needs more histories than the truth has).
 * The walk's time to an error: a walk's error falls as 1/sqrt(histories) and its time grows with
 * them, so walks of histories scaled by the square of the error ratio run until one is within
 * --match of the error; its time, scaled the same way to exactly that error, is the walk's time.
 * A speed-up above 1 is the global cube's lead. An error below half the truth's own is more than
 * the truth can tell: that row has no walk. Each walk has its own seed, and every walk of a scene
 * is a point of its Monte Carlo curve in the plot.
 */
#include "Studies.h"

#include "Measures.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"

#include "AccuracyPresets.h"
#include "MonteCarlo.h"
#include "SceneLibrary.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace globalcube
{
namespace bench
{
namespace
{
/// The seed of the truth; the walks that match an error take the seeds after it.
constexpr std::uint64_t TruthSeed = 1;
/// The first walk of a scene, in histories per voxel and channel.
constexpr long long PilotHistoriesPerVoxel = 100;
/// Walks at most to match one error (the pilot's counts among them).
constexpr int MaximumMatchingWalks = 6;
/// Fewest histories of a walk: a hundred for each of the walk's batches.
constexpr long long MinimumHistories = 1600;

/// A scene of --scenes: a name of the scene library and the parameters it overrides.
struct SceneSpec
{
  std::string Text;
  std::string Name;
  std::map<std::string, double> Parameters;
};

/// NAME[:PARAMETER=VALUE...]; a malformed text or a scene or parameter the library does not know
/// throws UsageError.
SceneSpec ParseSceneSpec(const std::string& text)
{
  SceneSpec spec{ text, {}, {} };
  std::istringstream fields(text);
  std::getline(fields, spec.Name, ':');
  for (std::string field; std::getline(fields, field, ':');)
  {
    const std::size_t equals = field.find('=');
    char* end = nullptr;
    const double value =
      equals == std::string::npos ? 0.0 : std::strtod(field.c_str() + equals + 1, &end);
    if (equals == std::string::npos || equals == 0 || end == field.c_str() + equals + 1 ||
      *end != '\0' || !std::isfinite(value))
    {
      throw cli::UsageError(
        "--scenes: '" + text + "' must be NAME[:PARAMETER=VALUE...], not '" + field + "'");
    }
    spec.Parameters[field.substr(0, equals)] = value;
  }
  try
  {
    SceneLibrary::Make(spec.Name, 2, spec.Parameters);
  }
  catch (const std::invalid_argument& error)
  {
    throw cli::UsageError("--scenes: " + std::string(error.what()));
  }
  return spec;
}

struct MonteCarloOptions
{
  std::vector<std::string> Scenes = { "haze-block", "wall", "lounge",
    "scattering-cube:albedo=0.99:beta=20" };
  std::vector<int> Sizes = { 16, 32, 64 };
  std::vector<Accuracy> Presets = { Accuracy::Draft, Accuracy::Balanced, Accuracy::Custom };
  long long TruthHistoriesPerVoxel = 4000;
  double Target = 0.02;
  double Match = 0.1;
  int Threads = 0;
  ReportFiles Report;
};

struct MonteCarloSetting
{
  SceneSpec Scene;
  int Size = 0;
};

/// A walk against the truth.
struct Walk
{
  long long Histories = 0;
  double Seconds = 0.0;
  double Error = 0.0; ///< RMS error of G, the truth's error taken out
};

struct MonteCarloRow
{
  std::string Scene;
  int Size = 0;
  std::string Method;
  int FrameBufferSize = 0;
  int HierarchyLevels = 0;
  long long Histories = 0; ///< the truth's, on its row
  double Seconds = 0.0;
  double CpuSeconds = 0.0;
  double Error = 0.0;
  double TruthError = 0.0;
  /// The walk that matches the row's error, and the walk's time to exactly that error.
  std::optional<Walk> Matching;
  double WalkSeconds = 0.0;
  std::optional<double> SpeedUp;
};

const char* const TruthMethod = "truth";
const char* const MonteCarloMethod = "monte-carlo";

class MonteCarloStudy : public Study<MonteCarloOptions, MonteCarloSetting, MonteCarloRow>
{
public:
  using Study::Study;

  std::vector<MonteCarloSetting> Plan() override
  {
    std::vector<MonteCarloSetting> plan;
    for (const std::string& text : this->Options.Scenes)
    {
      const SceneSpec spec = ParseSceneSpec(text);
      for (int size : this->Options.Sizes)
      {
        plan.push_back({ spec, size });
      }
    }
    return plan;
  }

  std::string Describe() const override
  {
    std::ostringstream text;
    text << "bench montecarlo: the global cube's presets (CPU backend, "
         << CpuThreads(this->Options.Threads) << " threads) and the Monte Carlo walk against a walk of "
         << this->Options.TruthHistoriesPerVoxel
         << " histories per voxel; the walk's time to each preset's error (matched within "
         << this->Options.Match * 100 << "%) and to " << this->Options.Target * 100 << "% RMS";
    return text.str();
  }

  void Measure(const MonteCarloSetting& setting, std::vector<MonteCarloRow>& rows) override
  {
    this->TheMedium = ToMedium(
      SceneLibrary::Make(setting.Scene.Name, setting.Size, setting.Scene.Parameters));
    this->Walks.clear();
    const long long voxels = static_cast<long long>(this->TheMedium.GetNumberOfVoxels());
    MonteCarloRow truth = this->NewRow(setting, TruthMethod);
    const auto start = std::chrono::steady_clock::now();
    const double cpu = ProcessCpuSeconds();
    this->TruthHistories = this->Options.TruthHistoriesPerVoxel * voxels;
    this->Truth = this->RunWalk(this->TruthHistories, TruthSeed);
    truth.CpuSeconds = ProcessCpuSeconds() - cpu;
    truth.Seconds = SecondsSince(start);
    this->TruthError =
      MeasureAgainstWalk(this->TheMedium, this->Truth, this->Truth.IncidentRadiation).WalkError;
    truth.Histories = this->TruthHistories;
    truth.Error = this->TruthError;
    truth.TruthError = this->TruthError;
    rows.push_back(truth);
    const std::size_t first = rows.size();

    for (Accuracy preset : this->Options.Presets)
    {
      SolverSettings settings = ApplyAccuracy(preset, this->TheMedium, SolverSettings());
      settings.NumberOfThreads = this->Options.Threads;
      MonteCarloRow row =
        this->NewRow(setting, preset == Accuracy::Custom ? "defaults" : GetChoiceToken(preset));
      row.FrameBufferSize = settings.FrameBufferSize;
      row.HierarchyLevels = settings.HierarchyLevels;
      const double before = ProcessCpuSeconds();
      const SolverResult result = TimedSolve(this->TheMedium, settings, row.Seconds);
      row.CpuSeconds = ProcessCpuSeconds() - before;
      row.Error = MeasureAgainstWalk(this->TheMedium, this->Truth, result.IncidentRadiation)
                    .GetEstimateError();
      this->MatchWalk(row);
      if (row.Matching)
      {
        row.SpeedUp = row.WalkSeconds / row.Seconds;
      }
      rows.push_back(row);
    }

    MonteCarloRow target = this->NewRow(setting, MonteCarloMethod);
    target.Error = this->Options.Target;
    this->MatchWalk(target);
    target.Seconds = target.WalkSeconds;
    double fastest = std::numeric_limits<double>::infinity();
    for (std::size_t r = first; r < rows.size(); ++r)
    {
      if (rows[r].Error <= this->Options.Target)
      {
        fastest = std::min(fastest, rows[r].Seconds);
      }
    }
    if (target.Matching && std::isfinite(fastest))
    {
      target.SpeedUp = target.WalkSeconds / fastest;
    }
    rows.push_back(target);
    this->Curves.push_back({ setting.Scene.Text + " " + std::to_string(setting.Size), {} });
    for (std::size_t r = first; r < rows.size() - 1; ++r)
    {
      this->Curves.back().Presets.push_back({ 0, rows[r].Seconds, rows[r].Error });
    }
    this->Curves.back().Walks = this->Walks;
  }

  std::vector<Column<MonteCarloRow>> Columns() const override
  {
    using Row = MonteCarloRow;
    const auto cube = [](std::function<vtkVariant(const Row&)> value)
    {
      return [value](const Row& row)
      { return row.FrameBufferSize > 0 ? value(row) : vtkVariant(); };
    };
    const auto matched = [](std::function<vtkVariant(const Walk&)> value)
    {
      return [value](const Row& row)
      { return row.Matching ? value(*row.Matching) : vtkVariant(); };
    };
    return {
      { "scene", [](const Row& row) { return vtkVariant(row.Scene); } },
      { "size", [](const Row& row) { return vtkVariant(row.Size); } },
      { "method", [](const Row& row) { return vtkVariant(row.Method); } },
      { "framebuffer", cube([](const Row& row) { return vtkVariant(row.FrameBufferSize); }) },
      { "hierarchy_levels", cube([](const Row& row) { return vtkVariant(row.HierarchyLevels); }) },
      { "histories",
        [](const Row& row) { return row.Histories > 0 ? vtkVariant(row.Histories) : vtkVariant(); } },
      { "seconds",
        [](const Row& row)
        {
          // The walk to the target has no time where no walk matched it.
          return row.Method == MonteCarloMethod && !row.Matching ? vtkVariant()
                                                                 : vtkVariant(row.Seconds);
        } },
      { "cpu_seconds",
        [](const Row& row) { return row.CpuSeconds > 0.0 ? vtkVariant(row.CpuSeconds) : vtkVariant(); } },
      { "rms_error_g", [](const Row& row) { return vtkVariant(row.Error); } },
      { "truth_error", [](const Row& row) { return vtkVariant(row.TruthError); } },
      { "walk_histories", matched([](const Walk& walk) { return vtkVariant(walk.Histories); }) },
      { "walk_seconds", matched([](const Walk& walk) { return vtkVariant(walk.Seconds); }) },
      { "walk_rms_error_g", matched([](const Walk& walk) { return vtkVariant(walk.Error); }) },
      { "walk_seconds_at_error",
        [](const Row& row) { return row.Matching ? vtkVariant(row.WalkSeconds) : vtkVariant(); } },
      { "speedup",
        [](const Row& row) { return row.SpeedUp ? vtkVariant(*row.SpeedUp) : vtkVariant(); } },
    };
  }

  Plot Draw(const std::vector<MonteCarloRow>&) const override
  {
    Plot plot("RMS error of G against the truth walk, against the wall time", "seconds",
      "RMS error of G", Plot::Axes::LogLog);
    for (const Curve& curve : this->Curves)
    {
      PlotSeries presets{ curve.Name + " global cube", {}, {}, true };
      for (const Walk& point : curve.Presets)
      {
        if (point.Error > 0.0)
        {
          presets.X.push_back(point.Seconds);
          presets.Y.push_back(point.Error);
        }
      }
      std::vector<Walk> walks = curve.Walks;
      std::sort(walks.begin(), walks.end(),
        [](const Walk& a, const Walk& b) { return a.Histories < b.Histories; });
      PlotSeries walk{ curve.Name + " Monte Carlo", {}, {} };
      for (const Walk& point : walks)
      {
        if (point.Error > 0.0)
        {
          walk.X.push_back(point.Seconds);
          walk.Y.push_back(point.Error);
        }
      }
      plot.Series.push_back(presets);
      plot.Series.push_back(walk);
    }
    return plot;
  }

private:
  /// What the plot draws of a scene: the presets' and the walks' (seconds, error).
  struct Curve
  {
    std::string Name;
    std::vector<Walk> Presets;
    std::vector<Walk> Walks;
  };

  static double SecondsSince(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  static MonteCarloRow NewRow(const MonteCarloSetting& setting, const std::string& method)
  {
    MonteCarloRow row;
    row.Scene = setting.Scene.Text;
    row.Size = setting.Size;
    row.Method = method;
    return row;
  }

  MonteCarloResult RunWalk(long long histories, std::uint64_t seed) const
  {
    MonteCarloSettings settings;
    settings.Histories = histories;
    settings.Seed = seed;
    settings.NumberOfThreads = this->Options.Threads;
    MonteCarloResult walk;
    MonteCarlo(this->TheMedium, settings).Solve(walk);
    return walk;
  }

  /// A walk of @p histories against the truth, kept among the scene's walks.
  void AddWalk(long long histories)
  {
    Walk walk;
    walk.Histories = histories;
    const auto start = std::chrono::steady_clock::now();
    const MonteCarloResult estimate =
      this->RunWalk(histories, TruthSeed + 1 + static_cast<std::uint64_t>(this->Seeds++));
    walk.Seconds = SecondsSince(start);
    walk.Error = MeasureAgainstWalk(this->TheMedium, this->Truth, estimate.IncidentRadiation)
                   .GetEstimateError();
    this->Walks.push_back(walk);
  }

  /// The walk whose error is nearest @p error (by ratio); the scene's walks must not be empty.
  const Walk& Nearest(double error) const
  {
    const auto distance = [error](const Walk& walk)
    { return walk.Error > 0.0 ? std::fabs(std::log(walk.Error / error)) : HUGE_VAL; };
    return *std::min_element(this->Walks.begin(), this->Walks.end(),
      [&distance](const Walk& a, const Walk& b) { return distance(a) < distance(b); });
  }

  /// The walk that matches @p row's error into row.Matching and its time to that error into
  /// row.WalkSeconds; none where the error is below what the truth resolves or would need more
  /// histories than the truth has.
  void MatchWalk(MonteCarloRow& row)
  {
    const double error = row.Error;
    row.TruthError = this->TruthError;
    if (error < 0.5 * this->TruthError)
    {
      return;
    }
    if (this->Walks.empty())
    {
      const long long voxels = static_cast<long long>(this->TheMedium.GetNumberOfVoxels());
      this->AddWalk(std::max(MinimumHistories, PilotHistoriesPerVoxel * voxels));
    }
    for (int walks = 1;; ++walks)
    {
      const Walk& nearest = this->Nearest(error);
      const double ratio = nearest.Error > 0.0 ? nearest.Error / error : 0.25;
      if (std::fabs(ratio - 1.0) <= this->Options.Match)
      {
        row.Matching = nearest;
        row.WalkSeconds = nearest.Seconds * ratio * ratio;
        return;
      }
      const long long histories = std::max(MinimumHistories,
        static_cast<long long>(std::llround(nearest.Histories * ratio * ratio)));
      if (walks >= MaximumMatchingWalks || histories > this->TruthHistories ||
        histories == nearest.Histories)
      {
        return;
      }
      this->AddWalk(histories);
    }
  }

  Medium TheMedium;
  MonteCarloResult Truth;
  long long TruthHistories = 0;
  double TruthError = 0.0; ///< the truth's own statistical error (MeasureAgainstWalk)
  std::vector<Walk> Walks;
  int Seeds = 0;
  std::vector<Curve> Curves;
};
} // namespace

void AddMonteCarloStudy(CLI::App& program)
{
  auto options = std::make_shared<MonteCarloOptions>();
  CLI::App* command = AddStudy<MonteCarloStudy>(program, "montecarlo",
    "The global cube against the Monte Carlo walk of the same medium: each preset's error and "
    "time, and the walk's time to the same error.",
    options, options->Report);
  cli::AddOption(*command, "--scenes", options->Scenes,
    "the scenes, NAME[:PARAMETER=VALUE...] (globalcube scenes lists them)");
  AddGridSizesOption(*command, options->Sizes)->description("voxels along each axis, a run each");
  cli::AddChoiceListOption(
    *command, "--presets", options->Presets, "the accuracy presets (custom: the defaults)");
  cli::AddOption(*command, "--truth-histories", options->TruthHistoriesPerVoxel,
    "histories of the truth walk per voxel and channel")
    ->check(cli::AtLeast(1));
  cli::AddOption(*command, "--target", options->Target, "the RMS error of G to reach")
    ->check(cli::Interval('(', 0, 1, ')'));
  cli::AddOption(*command, "--match", options->Match,
    "how close a walk's error must come to the one it matches, relative")
    ->check(cli::Interval('(', 0, 1, ')'));
  AddThreadsOption(*command, options->Threads);
}

} // namespace bench
} // namespace globalcube
