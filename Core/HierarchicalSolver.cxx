// SPDX-License-Identifier: BSD-3-Clause
#include "HierarchicalSolver.h"

#include "Discretisation.h"
#include "Effects.h"
#include "ElementTree.h"
#include "HaarPyramid.h"
#include "MediumHierarchy.h"
#include "ProgressPlan.h"
#include "RefinementOracles.h"
#include "Relaxation.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace globalcube
{
namespace
{
using Clock = std::chrono::steady_clock;

/// The update to which the light is relaxed between refinements: enough for the dynamic oracle,
/// whose thresholds are far coarser, and a fraction of the sweeps to the tolerance.
constexpr double RefinementTolerance = 1e-2;

/// Faces darker than this fraction of the brightest converge in absolute terms (LargestUpdate).
constexpr float DarkFaces = 1e-3f;

/**
 * The largest relative change from @p before to @p after of @p count values, relative to the new
 * value but to no less than @p floor: a refinement leaves light inside opaque or shadowed children
 * that then decays towards 0 geometrically, with a relative change that never gets small.
 */
double LargestUpdate(const float* before, const float* after, std::size_t count, float floor)
{
  double largest = 0.0;
  for (std::size_t n = 0; n < count; ++n)
  {
    const float scale = std::max(after[n], floor);
    if (scale > 0.0f)
    {
      largest = std::max(largest, static_cast<double>(std::fabs(after[n] - before[n]) / scale));
    }
  }
  return largest;
}

/// The global cube on the grid of one level, at that level's R, and the outputs of its last sweep.
struct LevelDiscretisation : Discretisation
{
  using Discretisation::Discretisation;
  SweepOutputs Outputs;
};

using LevelDiscretisations = std::vector<std::unique_ptr<LevelDiscretisation>>;

/// The discretisation of every level of @p media, level m at R_m.
LevelDiscretisations Discretise(const MediumHierarchy& media, const SolverSettings& settings)
{
  LevelDiscretisations levels;
  const bool directLight = UsesDirectLight(settings, AnalyseEffects(media.GetMedium(0)));
  for (int m = 0; m <= media.GetNumberOfLevels(); ++m)
  {
    levels.push_back(
      std::make_unique<LevelDiscretisation>(media.GetMedium(m), settings.GetLevelFrameBufferSize(m),
        CellModelOptions(), directLight, settings.GetGatherSchedule()));
  }
  return levels;
}

/// The faces of every cell of every level that a sweep of zero faces gives (Q e as each level's
/// cell model emits it, or the first-collision source of its direct light once it is made).
std::vector<std::vector<float>> LevelEmission(const LevelDiscretisations& levels)
{
  std::vector<std::vector<float>> emission(levels.size());
  for (std::size_t m = 0; m < levels.size(); ++m)
  {
    levels[m]->SourceFaces(emission[m]);
  }
  return emission;
}

/// The faces of level @p m's cells from the faces @p finer of level m - 1: each face the mean of
/// the children's faces on its side (as ElementTree::Synchronise aggregates them).
std::vector<float> AggregateFaces(const ElementTree& tree, int m, const std::vector<float>& finer)
{
  const int channels = tree.GetNumberOfChannels();
  const std::size_t cells = tree.GetLevel(m).State.size();
  std::vector<float> faces(cells * FaceCount * channels, 0.0f);
  for (std::size_t cell = 0; cell < cells; ++cell)
  {
    std::array<double, FaceCount * 3> sums{};
    std::array<int, FaceCount> counts{};
    tree.ForEachChild(m, cell,
      [&](std::size_t child, unsigned onParent)
      {
        for (int f = 0; f < FaceCount; ++f)
        {
          if (onParent & (1u << f))
          {
            ++counts[f];
            for (int c = 0; c < channels; ++c)
            {
              sums[f * channels + c] += finer[(child * FaceCount + f) * channels + c];
            }
          }
        }
      });
    for (int f = 0; f < FaceCount; ++f)
    {
      for (int c = 0; c < channels && counts[f] > 0; ++c)
      {
        faces[(cell * FaceCount + f) * channels + c] =
          static_cast<float>(sums[f * channels + c] / counts[f]);
      }
    }
  }
  return faces;
}

/// Copies the per-cell values @p swept of the leaves @p leaves into @p values.
void CopyLeafValues(const std::vector<float>& swept, const std::vector<std::size_t>& leaves,
  int channels, std::vector<float>& values)
{
  for (std::size_t cell : leaves)
  {
    std::copy_n(swept.begin() + cell * channels, channels, values.begin() + cell * channels);
  }
}

/**
 * The sweep of every leaf of an element tree, each on its level's grid, over the leaves' faces
 * packed in leaf order (ElementTree::PackLeaves): the operator the relaxation (Jacobi or GMRES)
 * drives between refinements. A sweep gathers level by level from the synchronised faces.
 */
class LeafSweep : public SweepOperator
{
public:
  /// Its sweeps need every level's operator (Discretisation::MakeOperator).
  LeafSweep(ElementTree& tree, LevelDiscretisations& levels)
    : Tree(tree)
    , Levels(levels)
  {
  }

  /// The estimated work of a sweep (ProgressPlan.h): the leaves of each level on its grid.
  double EstimateWork() const
  {
    double work = 0.0;
    for (int m = 0; m <= this->Tree.GetTopLevel(); ++m)
    {
      work += this->Levels[m]->EstimateSweepWork(this->Tree.GetLevel(m).Leaves.size());
    }
    return work;
  }

  void LoadFaces(const std::vector<float>& faces) override { this->Tree.UnpackLeafFaces(faces); }
  /// The receivers are the tree's leaves.
  void SetReceivers(const std::vector<std::size_t>&) override {}
  bool Sweep(const std::function<bool(double)>& progress, SweepTally& tally) override
  {
    tally = SweepTally();
    const double work = this->EstimateWork();
    double swept = 0.0;
    for (int m = 0; m <= this->Tree.GetTopLevel(); ++m)
    {
      ElementLevel& cells = this->Tree.GetLevel(m);
      if (cells.Leaves.empty())
      {
        continue;
      }
      SweepOperator& sweep = this->Levels[m]->GetOperator();
      const double levelWork = this->Levels[m]->EstimateSweepWork(cells.Leaves.size());
      const double before = swept / work;
      const double share = levelWork / work;
      SweepTally levelTally;
      sweep.SetReceivers(cells.Leaves);
      sweep.LoadFaces(cells.Faces);
      if (!sweep.Sweep([&](double fraction)
            { return !progress || progress(before + share * fraction); },
            levelTally))
      {
        return false;
      }
      sweep.StoreOutputs(this->Levels[m]->Outputs);
      tally.AddWork(levelTally);
      swept += levelWork;
    }
    tally.MaxUpdate = this->TakeFaces(false);
    this->TallyIncident(tally);
    this->TakeOutputs();
    return true;
  }
  /// The leaves' faces become their last sweep's, and every level is synchronised.
  void ChainFaces() override
  {
    this->TakeFaces(true);
    this->Tree.Synchronise();
  }
  void StoreFaces(std::vector<float>& faces) override
  {
    faces = this->Tree.PackLeaves(
      [this](int m) -> const std::vector<float>& { return this->Levels[m]->Outputs.Faces; });
  }
  /// The new faces of the leaves, packed; their other outputs are in the tree (every sweep puts
  /// them there, TakeOutputs).
  void StoreOutputs(SweepOutputs& outputs) override { this->StoreFaces(outputs.Faces); }
  /// The device of the top level's sweeps (every level runs on the same backend).
  std::string GetDeviceDescription() const override
  {
    return this->Levels.back()->GetOperator().GetDeviceDescription();
  }

private:
  /// The leaves' radiosity, G and absorbed power from their last sweep, into the tree.
  void TakeOutputs()
  {
    const int channels = this->Tree.GetNumberOfChannels();
    for (int m = 0; m <= this->Tree.GetTopLevel(); ++m)
    {
      ElementLevel& cells = this->Tree.GetLevel(m);
      const SweepOutputs& swept = this->Levels[m]->Outputs;
      CopyLeafValues(swept.Radiosity, cells.Leaves, channels, cells.Radiosity);
      CopyLeafValues(swept.IncidentRadiation, cells.Leaves, channels, cells.IncidentRadiation);
      CopyLeafValues(
        swept.AbsorbedPowerDensity, cells.Leaves, channels, cells.AbsorbedPowerDensity);
    }
  }

  /// The change of the leaves' G in their levels' last sweep over the G the tree holds.
  void TallyIncident(SweepTally& tally) const
  {
    const int channels = this->Tree.GetNumberOfChannels();
    for (int m = 0; m <= this->Tree.GetTopLevel(); ++m)
    {
      const ElementLevel& cells = this->Tree.GetLevel(m);
      const std::vector<float>& swept = this->Levels[m]->Outputs.IncidentRadiation;
      const double volume = this->Levels[m]->TheMedium.GetVoxelVolume();
      for (std::size_t cell : cells.Leaves)
      {
        tally.AddIncident(cells.IncidentRadiation.data() + cell * channels,
          swept.data() + cell * channels, channels, volume);
      }
    }
  }

  /// The brightest face value of the leaves' last sweep.
  float BrightestSweptFace() const
  {
    const std::size_t width = FaceCount * this->Tree.GetNumberOfChannels();
    float brightest = 0.0f;
    for (int m = 0; m <= this->Tree.GetTopLevel(); ++m)
    {
      const std::vector<float>& swept = this->Levels[m]->Outputs.Faces;
      for (std::size_t cell : this->Tree.GetLevel(m).Leaves)
      {
        const auto own = swept.begin() + cell * width;
        brightest = std::max(brightest, *std::max_element(own, own + width));
      }
    }
    return brightest;
  }

  /**
   * The largest relative change of a leaf's faces in its level's last sweep, over the faces loaded
   * before it (faces darker than DarkFaces times the brightest count as that bright); with
   * @p take the new faces replace them.
   */
  double TakeFaces(bool take)
  {
    const std::size_t width = FaceCount * this->Tree.GetNumberOfChannels();
    const float floor = DarkFaces * this->BrightestSweptFace();
    double maxUpdate = 0.0;
    for (int m = 0; m <= this->Tree.GetTopLevel(); ++m)
    {
      ElementLevel& cells = this->Tree.GetLevel(m);
      for (std::size_t cell : cells.Leaves)
      {
        const float* swept = this->Levels[m]->Outputs.Faces.data() + cell * width;
        float* faces = cells.Faces.data() + cell * width;
        maxUpdate = std::max(maxUpdate, LargestUpdate(faces, swept, width, floor));
        if (take)
        {
          std::copy_n(swept, width, faces);
        }
      }
    }
    return maxUpdate;
  }

  ElementTree& Tree;
  LevelDiscretisations& Levels;
};

/**
 * One hierarchical run: stage l = M, ..., 0 refines the leaves above level l the oracles select
 * and relaxes the leaves, until nothing is left to refine and the update is below the tolerance;
 * then every voxel gathers from the converged hierarchy (the final gathers).
 */
class StagedRelaxation
{
public:
  StagedRelaxation(const Medium& medium, const SolverSettings& settings,
    const FlatSolver::ProgressCallback& progress, const SweepOperatorFactory& factory)
    : Started(Clock::now())
    , Settings(settings)
    , Factory(factory)
    , Media(medium, settings.HierarchyLevels)
    , Levels(Discretise(this->Media, settings))
    , Tree(this->Media, LevelEmission(this->Levels))
    , TheStaticOracle(this->Media, settings.EmissionThreshold, settings.OpacityThreshold)
    , Sweep(this->Tree, this->Levels)
    , Plan(progress)
    , Contraction(Relaxation::ExpectContraction(settings, medium))
  {
  }

  bool Run(SolverResult& result)
  {
    const int top = this->Settings.HierarchyLevels;
    this->PlanRun();
    RelaxationStep tables = Discretisation::SetupRow(RelaxationStep::Kind::Setup, top);
    tables.Seconds = std::chrono::duration<double>(Clock::now() - this->Started).count();
    this->SetupRows.assign(1, tables);
    for (int m = top; m >= 0; --m)
    {
      if (!this->Levels[m]->MakeOperator(
            this->Factory, this->Plan.ReportStep(this->Setup[m], 0.0), this->Settings.Processes))
      {
        return false;
      }
      this->Levels[m]->AppendSetupRows(m, this->SetupRows);
    }
    if (this->Levels[0]->GetDirectLight())
    {
      // Every level's first-collision source is the voxels', aggregated as the tree aggregates
      // faces: the final gathers then start from the source the leaves carried.
      for (int m = 1; m <= top; ++m)
      {
        std::vector<float> finer;
        this->Levels[m - 1]->SourceFaces(finer);
        this->Levels[m]->SetSourceFaces(AggregateFaces(this->Tree, m, finer));
      }
      this->Tree.SetEmission(LevelEmission(this->Levels), true);
    }
    bool converged = true;
    for (int stage = top; stage >= 0; --stage)
    {
      int steps = 0;
      // Refine, relax far enough for the dynamic oracle, and again until it asks for nothing
      // more; then relax to the tolerance. The top level is never refined.
      if (stage<top&& this->Refine(stage)> 0)
      {
        do
        {
          if (!this->RelaxLeaves(stage, RefinementTolerance, steps))
          {
            return false;
          }
        } while (this->Refine(stage) > 0);
      }
      if (!this->RelaxLeaves(stage, this->Settings.ConvergenceTolerance, steps))
      {
        return false;
      }
      this->Plan.Complete(this->Stages[stage]);
      converged = converged && this->Residual < this->Settings.ConvergenceTolerance;
    }
    SweepOutputs gathered;
    if (!this->FinalGather(gathered))
    {
      return false;
    }
    this->Finish(result, gathered, converged);
    return true;
  }

private:
  /**
   * The phases of the run: every level's operator with its transport balance, the relaxations of
   * each stage (their sweeps, until the stage has its leaves, as if every cell of its level were
   * one), and the final gathers.
   */
  void PlanRun()
  {
    const double sweeps = Relaxation::ExpectRelaxationSweeps(this->Settings, this->Contraction);
    for (const std::unique_ptr<LevelDiscretisation>& level : this->Levels)
    {
      this->Setup.push_back(this->Plan.AddPhase(1.0, level->EstimateSetupWork()));
      if (this->Settings.Processes)
      {
        this->Plan.DeferAborts(this->Setup.back());
      }
    }
    for (const std::unique_ptr<LevelDiscretisation>& level : this->Levels)
    {
      const double work = level->EstimateSweepWork(level->TheMedium.GetNumberOfVoxels());
      this->Stages.push_back(this->Plan.AddPhase(sweeps, work));
    }
    const LevelDiscretisation& voxels = *this->Levels[0];
    this->Gathers = this->Plan.AddPhase(std::max(1, this->Settings.FinalGathers),
      voxels.EstimateSweepWork(voxels.TheMedium.GetNumberOfVoxels()));
  }

  /// One refinement pass above level @p stage (RefineLeaves); the number of leaves split.
  std::size_t Refine(int stage)
  {
    return RefineLeaves(
      this->Tree, stage, this->TheStaticOracle, this->Settings.RadiosityThreshold);
  }

  /// Relaxes the current leaves (Relaxation over the LeafSweep) until the update is below
  /// @p tolerance (or the tolerance); false when aborted.
  bool RelaxLeaves(int stage, double tolerance, int& steps)
  {
    SolverSettings settings = this->Settings;
    settings.ConvergenceTolerance = std::max(tolerance, settings.ConvergenceTolerance);
    RelaxationStep row;
    row.Level = stage;
    row.Elements = this->Tree.GetNumberOfLeaves();
    for (int m = 0; m <= this->Tree.GetTopLevel(); ++m)
    {
      row.Rays += this->Tree.GetLevel(m).Leaves.size() *
        static_cast<std::size_t>(this->Levels[m]->Tables.GetNumberOfPixels());
    }
    // The stage's sweeps are forecast to the tolerance, through the refinements to come; a
    // refinement changes the leaves, and so what a sweep costs.
    const ProgressPlan::Phase phase = this->Stages[stage];
    this->Plan.SetStepCost(phase, this->Sweep.EstimateWork());
    const Relaxation::Progress progress = { this->Plan, phase, this->Settings.ConvergenceTolerance,
      this->Contraction };
    const auto leafEmission = [this](int m) -> const std::vector<float>&
    { return this->Tree.GetLevel(m).Emission; };
    const auto leafFaces = [this](int m) -> const std::vector<float>&
    { return this->Tree.GetLevel(m).Faces; };
    Relaxation relaxation(
      this->Sweep, this->Tree.PackLeaves(leafEmission), settings, progress, row, steps);
    // The leaves of several levels are no grid to diffuse on: GMRES runs without preconditioner.
    if (!relaxation.Run(this->Tree.PackLeaves(leafFaces), Relaxation::Choose(settings)))
    {
      return false;
    }
    this->UsedGmres = this->UsedGmres || relaxation.UsedGmres();
    this->Contraction = relaxation.GetContraction();
    this->Sweep.ChainFaces();
    std::vector<RelaxationStep>& relaxed = relaxation.GetSteps();
    steps += static_cast<int>(relaxed.size());
    this->Steps.insert(this->Steps.end(), relaxed.begin(), relaxed.end());
    this->Residual = relaxation.GetResidual();
    return true;
  }

  /**
   * The final gather: every voxel gathers once from the converged hierarchy (the faces of coarse
   * leaves repeated in their voxels), so that the voxels inside coarse leaves see the scene at
   * full resolution -- radiosity's final gather. Its update, the convergence table's last row,
   * is how far the hierarchical answer is from the flat one's fixed point.
   */
  bool FinalGather(SweepOutputs& outputs)
  {
    LevelDiscretisation& grid = *this->Levels[0];
    std::vector<float>& faces = this->Tree.GetLevel(0).Faces;
    SweepOperator& sweep = grid.GetOperator();
    const int gathers = std::max(1, this->Settings.FinalGathers);
    const std::size_t count = grid.TheMedium.GetNumberOfVoxels();
    // G of the hierarchy, its leaves' values repeated in the voxels they cover.
    const std::vector<float> relaxed = this->Tree.GetLevel(0).IncidentRadiation;
    std::vector<float> previous = relaxed;
    sweep.SetReceivers({});
    for (int gather = 0; gather < gathers; ++gather)
    {
      const Clock::time_point start = Clock::now();
      SweepTally tally;
      sweep.LoadFaces(faces);
      if (!sweep.Sweep(this->Plan.ReportStep(this->Gathers, gather), tally))
      {
        return false;
      }
      sweep.StoreOutputs(outputs);
      RelaxationStep row;
      row.Type = RelaxationStep::Kind::Gather;
      row.Level = 0;
      row.Step = this->Steps.empty() ? 1 : this->Steps.back().Step + 1;
      row.Elements = count;
      row.Rays = count * static_cast<std::size_t>(grid.Tables.GetNumberOfPixels());
      row.SetWork(tally);
      const float brightest = *std::max_element(outputs.Faces.begin(), outputs.Faces.end());
      row.MaxUpdate = LargestUpdate(
        faces.data(), outputs.Faces.data(), outputs.Faces.size(), DarkFaces * brightest);
      row.Change = RelativeIncidentChange(previous, outputs.IncidentRadiation);
      row.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
      this->Steps.push_back(row);
      faces = outputs.Faces;
      previous = outputs.IncidentRadiation;
    }
    this->GatherChange = RelativeIncidentChange(relaxed, previous);
    return true;
  }

  void Finish(SolverResult& result, SweepOutputs& gathered, bool converged)
  {
    result.TakeOutputs(std::move(gathered), this->Tree.GetNumberOfChannels());
    this->Levels[0]->ToVoxelMeans(result.IncidentRadiationComputed, result.IncidentRadiation);
    this->Levels[0]->AddUnrelaxedFaces(result.Faces);
    result.Direct = DescribeDirectPass(this->Levels[0]->GetDirectLight());
    result.Device = this->Sweep.GetDeviceDescription();
    result.Steps = std::move(this->Steps);
    result.Setup = std::move(this->SetupRows);
    result.Iterations = static_cast<int>(result.Steps.size());
    result.Residual = this->Residual;
    result.Converged = converged;
    result.GatherChange = this->GatherChange;
    result.Accelerated = this->UsedGmres;
    result.SmallestTransportCorrection = this->Levels[0]->GetBalance().SmallestCorrection;
    result.LargestTransportCorrection = this->Levels[0]->GetBalance().LargestCorrection;
    result.Hierarchy.clear();
    for (int m = 0; m <= this->Tree.GetTopLevel(); ++m)
    {
      result.Hierarchy.push_back(this->Tree.Describe(m));
    }
  }

  const Clock::time_point Started; ///< before the medium's pyramid
  const SolverSettings& Settings;
  const SweepOperatorFactory& Factory;
  const MediumHierarchy Media;
  LevelDiscretisations Levels;
  ElementTree Tree;
  const StaticOracle TheStaticOracle;
  LeafSweep Sweep;
  ProgressPlan Plan;
  std::vector<ProgressPlan::Phase> Setup;  ///< per level: its operator
  std::vector<ProgressPlan::Phase> Stages; ///< per stage: its relaxations
  ProgressPlan::Phase Gathers = 0;
  /// Of the update per sweep, as the last relaxation observed it (expected before the first).
  double Contraction;
  std::vector<RelaxationStep> SetupRows;
  std::vector<RelaxationStep> Steps;
  bool UsedGmres = false;     ///< some relaxation ran GMRES
  double GatherChange = 0.0;  ///< SolverResult::GatherChange
  double Residual = INFINITY; ///< the last relaxation's
};
} // namespace

HierarchicalSolver::HierarchicalSolver(const Medium& medium, const SolverSettings& settings)
  : TheMedium(medium)
  , Settings(settings)
{
}

bool HierarchicalSolver::Solve(SolverResult& result, const FlatSolver::ProgressCallback& progress,
  const SweepOperatorFactory& backend) const
{
  const int maximum = HaarPyramid::GetMaximumLevels(this->TheMedium.GetExtent());
  if (this->Settings.HierarchyLevels < 0 || this->Settings.HierarchyLevels > maximum)
  {
    throw std::invalid_argument("HierarchyLevels must be between 0 and " + std::to_string(maximum) +
      " for this grid (" + std::to_string(this->Settings.HierarchyLevels) + " was asked for)");
  }
  if (this->Settings.HierarchyLevels == 0)
  {
    return FlatSolver(this->TheMedium, this->Settings).Solve(result, progress, backend);
  }
  const auto solve = [&](const Medium& medium, SolverResult& computed)
  {
    bool finished = false;
    const vtkSMPTools::Config threads(this->Settings.NumberOfThreads, "STDThread", false);
    vtkSMPTools::LocalScope(threads,
      [&]()
      { finished = StagedRelaxation(medium, this->Settings, progress, backend).Run(computed); });
    return finished;
  };
  return SolveWithEffects(this->TheMedium, this->Settings, result, solve);
}

std::size_t HierarchicalSolver::EstimateMemory(const Medium& medium, const SolverSettings& settings)
{
  if (settings.HierarchyLevels <= 0)
  {
    return FlatSolver::EstimateMemory(medium, settings);
  }
  // The largest frame buffer of any level (a level's may be set above the voxels').
  SolverSettings largest = settings;
  for (int m = 0; m <= settings.HierarchyLevels; ++m)
  {
    largest.FrameBufferSize =
      std::max(largest.FrameBufferSize, settings.GetLevelFrameBufferSize(m));
  }
  const std::size_t flat = FlatSolver::EstimateMemory(medium, largest);
  // Every level at most as large as the voxels' (8/7 of them in all), plus the five Haar
  // pyramids of MediumHierarchy (lowpass and seven details per cell) and their inputs.
  const std::size_t values = medium.GetNumberOfVoxels() * medium.GetNumberOfChannels();
  return flat * 8 / 7 + values * sizeof(float) * (5 * (2 + HaarPyramid::DetailTypes) + 4);
}

} // namespace globalcube
