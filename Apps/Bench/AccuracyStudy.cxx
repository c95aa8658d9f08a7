// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube-bench accuracy`: every setting that trades accuracy for time, run on the same scenes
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
 * - directlight: the flat solve at each R of --framebuffers below the reference's with the direct
 *   light on and off (the framebuffer group leaves it to the effects analysis);
 * - gather: the flat solve at R = --framebuffer, --tolerance, with the multi-level gather
 *   (GatherPyramid.h; as many levels as the grid has) at each footprint of --gather-footprints;
 * - preset: the four accuracy presets as ApplyAccuracy sets them for the scene.
 * A row scores its seconds (wall time; and the process's CPU seconds, which other jobs on a shared
 * machine do not inflate), the peak resident memory of the process during its run, and the RMS
 * (the paper's eq. 35) and the maximum relative error of G and of Radiosity against the reference,
 * the maximum over the entries whose reference is at least 1e-3 of the reference's largest (all
 * channels together). A row whose settings an earlier row of the scene ran reuses that run. The
 * rows that no other row of their scene beats in both seconds and RMS error of G (errors within 2%
 * of each other counting as equal) are the scene's Pareto front. --monte-carlo NAME:HISTORIES
 * adds a row to those scenes: how far the reference itself is from the Monte Carlo estimate of G
 * (MonteCarlo.h), and that estimate's standard error.
 */
#include "Studies.h"

#include "Measures.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"

#include "AccuracyPresets.h"
#include "HaarPyramid.h"
#include "MonteCarlo.h"
#include "vtkGlobalCubeSweepBackend.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace globalcube
{
/// The groups of settings `bench accuracy --groups` runs.
enum class AccuracyGroup
{
  FrameBuffer,
  Tolerance,
  Acceleration,
  Hierarchy,
  Backend,
  DirectLight,
  Gather,
  Preset
};

template <>
struct ChoiceNames<AccuracyGroup>
{
  static constexpr std::array<const char*, 8> Names = { "Framebuffer", "Tolerance", "Acceleration",
    "Hierarchy", "Backend", "DirectLight", "Gather", "Preset" };
};

namespace bench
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
const char* const ReferenceGroup = "reference";
const char* const MonteCarloGroup = "monte-carlo";

/// NAME:N[:M]: a name and one or two whole numbers >= 1 (empty where @p text is not one).
std::vector<long long> ParseNamedNumbers(const std::string& text, std::string& name)
{
  std::istringstream fields(text);
  std::getline(fields, name, ':');
  std::vector<long long> numbers;
  for (std::string field; std::getline(fields, field, ':');)
  {
    char* end = nullptr;
    const long long value = std::strtoll(field.c_str(), &end, 10);
    if (field.empty() || *end != '\0' || value < 1)
    {
      return {};
    }
    numbers.push_back(value);
  }
  return name.empty() ? std::vector<long long>() : numbers;
}

/// The check of a NAME:N (or, with @p most 2, NAME:N[:M]) item.
CLI::Validator NamedNumbers(std::size_t most)
{
  const std::string form = most > 1 ? "NAME:N[:M]" : "NAME:N";
  return CLI::Validator(
    [form, most](std::string& text)
    {
      std::string name;
      const std::size_t count = ParseNamedNumbers(text, name).size();
      return count >= 1 && count <= most
        ? std::string()
        : "must be " + form + " with whole numbers >= 1, not '" + text + "'";
    },
    form);
}

struct AccuracyOptions
{
  std::vector<std::string> Scenes = { "haze-block:8", "wall:8", "lounge:16:64" };
  int Reference = 128;
  std::vector<AccuracyGroup> Groups = { AccuracyGroup::FrameBuffer, AccuracyGroup::Tolerance,
    AccuracyGroup::Acceleration, AccuracyGroup::Hierarchy, AccuracyGroup::Backend,
    AccuracyGroup::DirectLight, AccuracyGroup::Gather, AccuracyGroup::Preset };
  std::vector<int> FrameBuffers = { 2, 4, 8, 16, 32, 64 };
  int FrameBufferSize = defaults::FrameBufferSize;
  std::vector<double> Tolerances = { 1e-2, 1e-3, 1e-4, 1e-5, 1e-6 };
  double Tolerance = defaults::ConvergenceTolerance;
  std::vector<Acceleration> Methods = { Acceleration::Jacobi, Acceleration::Auto,
    Acceleration::Diffusion };
  std::vector<int> LevelsList = { 1, 2, 3 };
  std::vector<double> Thresholds = { 0.3, 0.1, 0.03 };
  std::vector<int> FinalGathers = { 1, 2 };
  std::vector<double> GatherFootprints = { 2.0, 4.0, 8.0 };
  Device TheDevice = Device::Auto;
  std::vector<std::string> MonteCarlo;
  int Threads = 0;
  ReportFiles Report;
};

/// A scene of --scenes and the R of its reference.
struct AccuracyScene
{
  std::string Name;
  Medium TheMedium;
  int ReferenceSize = 0;
  long long Histories = 0; ///< of its Monte Carlo row, 0 for none
};

/// A row to measure: a setting of a scene (or its Monte Carlo comparison).
struct AccuracySetting
{
  std::size_t Scene = 0;
  std::string Name;
  std::string Group;
  SolverSettings Settings;
  bool OpenGL = false;
};

/// Whether two settings compute the same thing (the hierarchy's settings count only with levels).
bool SameRun(const AccuracySetting& a, const AccuracySetting& b)
{
  const SolverSettings& x = a.Settings;
  const SolverSettings& y = b.Settings;
  const bool same = a.Scene == b.Scene && a.Group != MonteCarloGroup &&
    b.Group != MonteCarloGroup && a.OpenGL == b.OpenGL && x.FrameBufferSize == y.FrameBufferSize &&
    x.ConvergenceTolerance == y.ConvergenceTolerance &&
    x.MaximumIterations == y.MaximumIterations && x.Acceleration == y.Acceleration &&
    x.KrylovDimension == y.KrylovDimension && x.HierarchyLevels == y.HierarchyLevels &&
    x.DirectLight == y.DirectLight && x.GatherLevels == y.GatherLevels &&
    (x.GatherLevels == 1 || x.GatherFootprint == y.GatherFootprint);
  return same &&
    (x.HierarchyLevels == 0 ||
      (x.EmissionThreshold == y.EmissionThreshold && x.OpacityThreshold == y.OpacityThreshold &&
        x.RadiosityThreshold == y.RadiosityThreshold && x.FinalGathers == y.FinalGathers &&
        x.LevelFrameBufferSizes == y.LevelFrameBufferSizes));
}

struct AccuracyRow
{
  AccuracySetting Setting;
  std::string SameAs; ///< the earlier row whose run this one reuses
  double Seconds = 0.0;
  double CpuSeconds = 0.0;
  double PeakMiB = 0.0;
  int Steps = 0;
  bool Converged = false;
  bool DirectLight = false; ///< the direct pass ran
  double RmsG = 0.0;
  double MaxG = 0.0;
  double RmsRadiosity = 0.0;
  double MaxRadiosity = 0.0;
  double StandardErrorG = 0.0; ///< of the Monte Carlo estimate
  std::optional<bool> Pareto;  ///< known once every row of the scene is measured
};

std::string FormatSetting(const std::string& what, double value)
{
  std::ostringstream text;
  text << what << " " << value;
  return text.str();
}

class AccuracyStudy : public Study<AccuracyOptions, AccuracySetting, AccuracyRow>
{
public:
  using Study::Study;

  std::vector<AccuracySetting> Plan() override
  {
    for (const std::string& item : this->Options.Scenes)
    {
      AccuracyScene scene;
      const std::vector<long long> numbers = ParseNamedNumbers(item, scene.Name);
      scene.ReferenceSize =
        static_cast<int>(numbers.size() > 1 ? numbers[1] : this->Options.Reference);
      if (numbers[0] > limits::MaximumSceneSize ||
        scene.ReferenceSize > limits::MaximumFrameBufferSize)
      {
        throw cli::UsageError("--scenes: sizes and R must be between 1 and " +
          std::to_string(limits::MaximumFrameBufferSize) + ", not '" + item + "'");
      }
      scene.TheMedium = MakeScene(scene.Name, static_cast<int>(numbers[0]));
      this->Scenes.push_back(std::move(scene));
    }
    for (const std::string& item : this->Options.MonteCarlo)
    {
      std::string name;
      const long long histories = ParseNamedNumbers(item, name).front();
      for (AccuracyScene& scene : this->Scenes)
      {
        scene.Histories = scene.Name == name ? histories : scene.Histories;
      }
    }
    std::vector<AccuracySetting> plan;
    for (std::size_t s = 0; s < this->Scenes.size(); ++s)
    {
      this->PlanScene(s, plan);
    }
    // An unusable OpenGL context fails here, before the long runs.
    for (const AccuracySetting& setting : plan)
    {
      const Medium& medium = this->Scenes[setting.Scene].TheMedium;
      if (setting.OpenGL)
      {
        const std::string unsupported = this->OpenGL()->CheckSupport(
          medium.GetExtent(), medium.GetNumberOfChannels(), setting.Settings.FrameBufferSize);
        if (!unsupported.empty())
        {
          throw std::runtime_error("the backend row cannot run: " + unsupported);
        }
      }
    }
    this->PeakPerRun = ResetPeakMemory();
    this->BaselineMiB = PeakMemorySinceResetMiB();
    return plan;
  }

  std::string Describe() const override
  {
    std::ostringstream text;
    text << "bench accuracy: each setting against the flat solve at the reference R, tolerance "
         << ReferenceTolerance << ", Acceleration Auto; RMS (eq. 35) and maximum relative error "
         << "of G and Radiosity (the maximum where the reference is >= " << MaximumErrorFloor
         << " of its largest); peak resident MiB of the process "
         << (this->PeakPerRun ? "during each run" : "since its start") << " (" << this->BaselineMiB
         << " MiB before the runs); CPU backend unless the row says otherwise";
    return text.str();
  }

  void Measure(const AccuracySetting& setting, std::vector<AccuracyRow>& rows) override
  {
    AccuracyRow row;
    row.Setting = setting;
    const AccuracyScene& scene = this->Scenes[setting.Scene];
    const auto earlier = std::find_if(rows.begin(), rows.end(),
      [&setting](const AccuracyRow& other) { return SameRun(setting, other.Setting); });
    if (setting.Group == MonteCarloGroup)
    {
      this->CompareWithMonteCarlo(scene, row);
    }
    else if (earlier != rows.end())
    {
      row = *earlier;
      row.Setting = setting;
      row.SameAs = earlier->SameAs.empty() ? earlier->Setting.Name : earlier->SameAs;
    }
    else
    {
      ResetPeakMemory();
      const double cpu = ProcessCpuSeconds();
      SolverResult result = TimedSolve(scene.TheMedium, setting.Settings, row.Seconds,
        setting.OpenGL ? this->OpenGL()->GetSweepFactory() : SweepOperatorFactory());
      row.CpuSeconds = ProcessCpuSeconds() - cpu;
      row.PeakMiB = PeakMemorySinceResetMiB();
      row.Steps = static_cast<int>(result.Steps.size());
      row.Converged = result.Converged;
      row.DirectLight = result.Direct.Ran;
      if (setting.Group == ReferenceGroup)
      {
        this->Reference = std::move(result);
      }
      else
      {
        const SolverResult& reference = this->Reference;
        row.RmsG = RelativeError(result.IncidentRadiation, reference.IncidentRadiation);
        row.MaxG = MaximumRelativeError(
          result.IncidentRadiation, reference.IncidentRadiation, MaximumErrorFloor);
        row.RmsRadiosity = RelativeError(result.Radiosity, reference.Radiosity);
        row.MaxRadiosity =
          MaximumRelativeError(result.Radiosity, reference.Radiosity, MaximumErrorFloor);
      }
    }
    rows.push_back(row);
  }

  void Conclude(std::vector<AccuracyRow>& rows) override
  {
    for (std::size_t s = 0; s < this->Scenes.size(); ++s)
    {
      std::vector<AccuracyRow*> scene;
      for (AccuracyRow& row : rows)
      {
        if (row.Setting.Scene == s)
        {
          scene.push_back(&row);
        }
      }
      MarkPareto(scene);
      std::cout << this->Scenes[s].Name << ": Pareto front (seconds, RMS G):";
      for (const AccuracyRow* row : ParetoFront(rows, s))
      {
        std::cout << " " << row->Setting.Name << " (" << row->Seconds << " s, " << row->RmsG
                  << ");";
      }
      std::cout << std::endl;
    }
  }

  std::vector<Column<AccuracyRow>> Columns() const override;

  Plot Draw(const std::vector<AccuracyRow>& rows) const override
  {
    Plot plot("Error against time (lines: the Pareto fronts)", "seconds", "RMS relative error of G",
      Plot::Axes::LogLog);
    for (std::size_t s = 0; s < this->Scenes.size(); ++s)
    {
      const Medium& medium = this->Scenes[s].TheMedium;
      const std::string label =
        this->Scenes[s].Name + " " + std::to_string(medium.GetExtent()[0]) + "^3";
      PlotSeries all{ label, {}, {}, true };
      for (const AccuracyRow& row : rows)
      {
        // A log axis shows no zero: the reference and the rows that are its run stay off it.
        if (row.Setting.Scene == s && row.Setting.Group != MonteCarloGroup && row.RmsG > 0.0)
        {
          all.X.push_back(row.Seconds);
          all.Y.push_back(row.RmsG);
        }
      }
      PlotSeries line{ label + " Pareto front", {}, {} };
      for (const AccuracyRow* row : ParetoFront(rows, s))
      {
        line.X.push_back(row->Seconds);
        line.Y.push_back(row->RmsG);
      }
      plot.Series.push_back(all);
      plot.Series.push_back(line);
    }
    return plot;
  }

private:
  /// The OpenGL sweep backend on --device, made on first use.
  vtkGlobalCubeSweepBackend* OpenGL()
  {
    if (!this->Backend)
    {
      this->Backend.TakeReference(vtkGlobalCubeSweepBackend::New());
      if (!this->Backend)
      {
        throw std::runtime_error("the backend row cannot run: no accelerated sweep backend");
      }
      this->Backend->SetDevice(static_cast<int>(this->Options.TheDevice));
    }
    return this->Backend;
  }

  /// The settings of scene @p s: its reference, the rows of --groups, its Monte Carlo row.
  void PlanScene(std::size_t s, std::vector<AccuracySetting>& plan) const
  {
    const AccuracyScene& scene = this->Scenes[s];
    SolverSettings base;
    base.NumberOfThreads = this->Options.Threads;
    base.FrameBufferSize = this->Options.FrameBufferSize;
    base.ConvergenceTolerance = this->Options.Tolerance;
    const auto add = [&plan, s](const std::string& name, const std::string& group,
                       const SolverSettings& settings, bool openGL) {
      plan.push_back({ s, name, group, settings, openGL });
    };
    SolverSettings reference = base;
    reference.FrameBufferSize = scene.ReferenceSize;
    reference.ConvergenceTolerance = ReferenceTolerance;
    add("reference R " + std::to_string(scene.ReferenceSize), ReferenceGroup, reference, false);
    for (AccuracyGroup group : this->Options.Groups)
    {
      const std::string token = GetChoiceToken(group);
      SolverSettings settings = base;
      switch (group)
      {
        case AccuracyGroup::FrameBuffer:
          for (int size : this->Options.FrameBuffers)
          {
            settings.FrameBufferSize = size;
            if (size < scene.ReferenceSize)
            {
              add("R " + std::to_string(size), token, settings, false);
            }
          }
          break;
        case AccuracyGroup::Tolerance:
          for (double tolerance : this->Options.Tolerances)
          {
            settings.ConvergenceTolerance = tolerance;
            add(FormatSetting("tolerance", tolerance), token, settings, false);
          }
          break;
        case AccuracyGroup::Acceleration:
          for (Acceleration method : this->Options.Methods)
          {
            settings.ConvergenceTolerance = AccelerationTolerance;
            settings.Acceleration = method;
            add("acceleration " + GetChoiceToken(method), token, settings, false);
          }
          break;
        case AccuracyGroup::Hierarchy:
          this->PlanHierarchy(scene, base,
            [&](const std::string& name, const SolverSettings& h) { add(name, token, h, false); });
          break;
        case AccuracyGroup::Backend:
          settings.FrameBufferSize = BackendFrameBufferSize;
          add("backend opengl R " + std::to_string(BackendFrameBufferSize), token, settings, true);
          break;
        case AccuracyGroup::DirectLight:
          for (int size : this->Options.FrameBuffers)
          {
            for (DirectLighting direct : { DirectLighting::On, DirectLighting::Off })
            {
              settings.FrameBufferSize = size;
              settings.DirectLight = direct;
              if (size < scene.ReferenceSize)
              {
                add("R " + std::to_string(size) + " direct light " + GetChoiceToken(direct), token,
                  settings, false);
              }
            }
          }
          break;
        case AccuracyGroup::Gather:
          for (double footprint : this->Options.GatherFootprints)
          {
            settings.GatherLevels = limits::MaximumGatherLevels;
            settings.GatherFootprint = footprint;
            add(FormatSetting("gather footprint", footprint), token, settings, false);
          }
          break;
        case AccuracyGroup::Preset:
          for (Accuracy accuracy :
            { Accuracy::Draft, Accuracy::Balanced, Accuracy::Precise, Accuracy::Reference })
          {
            add("preset " + GetChoiceToken(accuracy), token,
              ApplyAccuracy(accuracy, scene.TheMedium, base), false);
          }
          break;
      }
    }
    if (scene.Histories > 0)
    {
      add("monte carlo " + std::to_string(scene.Histories) + " histories", MonteCarloGroup, base,
        false);
    }
  }

  /// Each levels, threshold and final gathers of the hierarchy group that the grid has.
  void PlanHierarchy(const AccuracyScene& scene, const SolverSettings& base,
    const std::function<void(const std::string&, const SolverSettings&)>& add) const
  {
    const int most = HaarPyramid::GetMaximumLevels(scene.TheMedium.GetExtent());
    for (int levels : this->Options.LevelsList)
    {
      for (double threshold : this->Options.Thresholds)
      {
        for (int gathers : this->Options.FinalGathers)
        {
          SolverSettings settings = base;
          settings.HierarchyLevels = levels;
          settings.RadiosityThreshold = threshold;
          settings.FinalGathers = gathers;
          if (levels <= most)
          {
            add("levels " + std::to_string(levels) + " " + FormatSetting("threshold", threshold) +
                " gathers " + std::to_string(gathers),
              settings);
          }
        }
      }
    }
  }

  /**
   * How far the scene's reference G is from the Monte Carlo estimate, over the voxels of finite
   * extinction (the walk sees only the surface of an opaque voxel, the global cube gives it the
   * radiation at its faces), relative to the estimate's norm.
   */
  void CompareWithMonteCarlo(const AccuracyScene& scene, AccuracyRow& row) const
  {
    MonteCarloSettings settings;
    settings.Histories = scene.Histories;
    settings.NumberOfThreads = this->Options.Threads;
    MonteCarloResult estimate;
    const double cpu = ProcessCpuSeconds();
    MonteCarlo(scene.TheMedium, settings).Solve(estimate);
    row.CpuSeconds = ProcessCpuSeconds() - cpu;
    row.Seconds = estimate.Seconds;
    const WalkDistance distance =
      MeasureAgainstWalk(scene.TheMedium, estimate, this->Reference.IncidentRadiation);
    row.RmsG = distance.Raw;
    row.StandardErrorG = distance.WalkError;
    std::vector<float> cube;
    std::vector<float> walk;
    for (std::size_t n = 0; n < estimate.IncidentRadiation.size(); ++n)
    {
      if (std::isfinite(scene.TheMedium.Extinction[n]))
      {
        cube.push_back(this->Reference.IncidentRadiation[n]);
        walk.push_back(static_cast<float>(estimate.IncidentRadiation[n]));
      }
    }
    row.MaxG = MaximumRelativeError(cube, walk, MaximumErrorFloor);
  }

  /**
   * Mark the rows of a scene that no other row beats: as fast or faster with an RMS error of G at
   * most ParetoErrorMargin larger (errors that close are the same for choosing a setting). The
   * reference, the rows that reuse its run and the Monte Carlo row have no place on the front.
   */
  static void MarkPareto(const std::vector<AccuracyRow*>& rows)
  {
    const std::string& reference = rows.front()->Setting.Name;
    const auto scored = [&reference](const AccuracyRow* row)
    {
      return row->Setting.Group != ReferenceGroup && row->Setting.Group != MonteCarloGroup &&
        row->SameAs != reference;
    };
    for (AccuracyRow* row : rows)
    {
      row->Pareto = scored(row) &&
        std::none_of(rows.begin(), rows.end(),
          [&](const AccuracyRow* other)
          {
            return scored(other) && other->Seconds <= row->Seconds &&
              other->RmsG <= (1.0 + ParetoErrorMargin) * row->RmsG &&
              (other->Seconds < row->Seconds || other->RmsG < row->RmsG);
          });
    }
  }

  /// The rows of scene @p scene on its Pareto front, fastest first.
  static std::vector<const AccuracyRow*> ParetoFront(
    const std::vector<AccuracyRow>& rows, std::size_t scene)
  {
    std::vector<const AccuracyRow*> front;
    for (const AccuracyRow& row : rows)
    {
      if (row.Setting.Scene == scene && row.Pareto.value_or(false))
      {
        front.push_back(&row);
      }
    }
    std::sort(front.begin(), front.end(),
      [](const AccuracyRow* a, const AccuracyRow* b) { return a->Seconds < b->Seconds; });
    return front;
  }

  std::vector<AccuracyScene> Scenes;
  vtkSmartPointer<vtkGlobalCubeSweepBackend> Backend;
  SolverResult Reference; ///< of the scene being measured
  bool PeakPerRun = false;
  double BaselineMiB = 0.0;
};

std::vector<Column<AccuracyRow>> AccuracyStudy::Columns() const
{
  using Row = AccuracyRow;
  using Value = std::function<vtkVariant(const Row&)>;
  // What a solve has is empty for the Monte Carlo row, what the hierarchy has for a flat solve.
  const auto solved = [](const Value& value)
  {
    return [value](const Row& row)
    { return row.Setting.Group != MonteCarloGroup ? value(row) : vtkVariant(); };
  };
  const auto setting = [solved](const std::function<vtkVariant(const SolverSettings&)>& value)
  { return solved([value](const Row& row) { return value(row.Setting.Settings); }); };
  const auto hierarchy = [setting](const std::function<vtkVariant(const SolverSettings&)>& value)
  {
    return setting(
      [value](const SolverSettings& s) { return s.HierarchyLevels > 0 ? value(s) : vtkVariant(); });
  };
  const auto scene = [this](const Row& row) -> const AccuracyScene&
  { return this->Scenes[row.Setting.Scene]; };
  return {
    { "scene", [scene](const Row& row) { return vtkVariant(scene(row).Name); } },
    { "size", [scene](const Row& row) { return vtkVariant(scene(row).TheMedium.GetExtent()[0]); } },
    { "channels",
      [scene](const Row& row) { return vtkVariant(scene(row).TheMedium.GetNumberOfChannels()); } },
    { "setting", [](const Row& row) { return vtkVariant(row.Setting.Name); } },
    { "group", [](const Row& row) { return vtkVariant(row.Setting.Group); } },
    { "backend",
      solved([](const Row& row) { return vtkVariant(row.Setting.OpenGL ? "opengl" : "cpu"); }) },
    { "framebuffer",
      setting([](const SolverSettings& s) { return vtkVariant(s.FrameBufferSize); }) },
    { "tolerance",
      setting([](const SolverSettings& s) { return vtkVariant(s.ConvergenceTolerance); }) },
    { "acceleration",
      setting([](const SolverSettings& s) { return vtkVariant(GetChoiceToken(s.Acceleration)); }) },
    { "levels", setting([](const SolverSettings& s) { return vtkVariant(s.HierarchyLevels); }) },
    { "direct_light", solved([](const Row& row) { return vtkVariant(row.DirectLight ? 1 : 0); }) },
    { "gather_levels",
      setting([](const SolverSettings& s) { return vtkVariant(s.GatherLevels); }) },
    { "gather_footprint",
      setting([](const SolverSettings& s)
        { return s.GatherLevels > 1 ? vtkVariant(s.GatherFootprint) : vtkVariant(); }) },
    { "radiosity_threshold",
      hierarchy([](const SolverSettings& s) { return vtkVariant(s.RadiosityThreshold); }) },
    { "final_gathers",
      hierarchy([](const SolverSettings& s) { return vtkVariant(s.FinalGathers); }) },
    { "steps", solved([](const Row& row) { return vtkVariant(row.Steps); }) },
    { "converged", solved([](const Row& row) { return vtkVariant(row.Converged ? 1 : 0); }) },
    { "seconds", [](const Row& row) { return vtkVariant(row.Seconds); } },
    { "cpu_seconds", [](const Row& row) { return vtkVariant(row.CpuSeconds); } },
    { "peak_mib", solved([](const Row& row) { return vtkVariant(row.PeakMiB); }) },
    { "rms_error_g", [](const Row& row) { return vtkVariant(row.RmsG); } },
    { "max_error_g", [](const Row& row) { return vtkVariant(row.MaxG); } },
    { "rms_error_radiosity", solved([](const Row& row) { return vtkVariant(row.RmsRadiosity); }) },
    { "max_error_radiosity", solved([](const Row& row) { return vtkVariant(row.MaxRadiosity); }) },
    { "pareto",
      [](const Row& row) { return row.Pareto ? vtkVariant(*row.Pareto ? 1 : 0) : vtkVariant(); } },
    { "same_as", [](const Row& row) { return vtkVariant(row.SameAs); } },
    { "standard_error_g",
      [](const Row& row) {
        return row.Setting.Group == MonteCarloGroup ? vtkVariant(row.StandardErrorG) : vtkVariant();
      } },
  };
}
} // namespace

void AddAccuracyStudy(CLI::App& program)
{
  auto options = std::make_shared<AccuracyOptions>();
  CLI::App* command = AddStudy<AccuracyStudy>(program, "accuracy",
    "Every setting that trades accuracy for time, on the same scenes against a reference: "
    "seconds, memory, errors of G and Radiosity, the Pareto fronts.",
    options, options->Report);
  cli::AddOption(*command, "--scenes", options->Scenes,
    "NAME:SIZE[:R]: the scenes, each at its size, against R (else --reference)")
    ->check(NamedNumbers(2));
  AddFrameBufferOption(*command, "--reference", options->Reference, "R of the references");
  cli::AddChoiceListOption(*command, "--groups", options->Groups, "the groups of settings");
  cli::AddOption(*command, "--framebuffers", options->FrameBuffers, "framebuffer: the R")
    ->check(cli::Between(limits::MinimumFrameBufferSize, limits::MaximumFrameBufferSize));
  AddFrameBufferOption(*command, "--framebuffer", options->FrameBufferSize,
    "R of the tolerance, acceleration and hierarchy rows (and the presets' base)");
  cli::AddOption(*command, "--tolerances", options->Tolerances, "tolerance: the tolerances")
    ->check(cli::Interval('(', 0, 1, ')'));
  AddToleranceOption(*command, options->Tolerance);
  cli::AddChoiceListOption(*command, "--methods", options->Methods, "acceleration: the methods");
  cli::AddOption(*command, "--levels-list", options->LevelsList, "hierarchy: the levels")
    ->check(cli::AtLeast(1));
  cli::AddOption(
    *command, "--thresholds", options->Thresholds, "hierarchy: the radiosity thresholds")
    ->check(cli::AtLeast(0));
  cli::AddOption(*command, "--final-gathers", options->FinalGathers, "hierarchy: the final gathers")
    ->check(cli::Between(limits::MinimumFinalGathers, limits::MaximumFinalGathers));
  cli::AddOption(*command, "--gather-footprints", options->GatherFootprints,
    "gather: the multi-level gather's footprints")
    ->check(cli::Between(limits::MinimumGatherFootprint, limits::MaximumGatherFootprint));
  cli::AddChoiceOption(*command, "--device", options->TheDevice, "backend: the OpenGL device");
  cli::AddOption(*command, "--monte-carlo", options->MonteCarlo,
    "NAME:HISTORIES: the reference of scene NAME against the Monte Carlo estimate")
    ->check(NamedNumbers(1));
  AddThreadsOption(*command, options->Threads);
}

} // namespace bench
} // namespace globalcube
