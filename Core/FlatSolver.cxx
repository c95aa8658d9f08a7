// SPDX-License-Identifier: BSD-3-Clause
#include "FlatSolver.h"

#include "DiffusionPreconditioner.h"
#include "Discretisation.h"
#include "Effects.h"
#include "GatherPyramid.h"
#include "ProgressPlan.h"
#include "Relaxation.h"
#include "TransportBalance.h"
#include "VoxelTraversal.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

namespace globalcube
{
namespace
{
using Clock = std::chrono::steady_clock;

/**
 * The sweep operator of a grid restricted to some of its voxels: the relaxation's unknowns are
 * their faces only (packed in voxel order), every other voxel keeps the faces it was given.
 */
class ReceiverSubsetSweep : public SweepOperator
{
public:
  ReceiverSubsetSweep(SweepOperator& grid, const std::vector<std::size_t>& voxels,
    std::vector<float> fixedFaces, int channels)
    : Grid(grid)
    , Voxels(voxels)
    , Faces(std::move(fixedFaces))
    , Values(static_cast<std::size_t>(FaceCount) * channels)
  {
    this->Grid.SetReceivers(this->Voxels);
  }

  /// The subset's faces out of a grid's.
  std::vector<float> Pack(const std::vector<float>& grid) const
  {
    std::vector<float> packed(this->Voxels.size() * this->Values);
    for (std::size_t r = 0; r < this->Voxels.size(); ++r)
    {
      std::copy_n(grid.begin() + this->Voxels[r] * this->Values, this->Values,
        packed.begin() + r * this->Values);
    }
    return packed;
  }
  /// The grid's faces: the fixed ones, and @p packed for the subset.
  const std::vector<float>& Unpack(const std::vector<float>& packed)
  {
    for (std::size_t r = 0; r < this->Voxels.size(); ++r)
    {
      std::copy_n(packed.begin() + r * this->Values, this->Values,
        this->Faces.begin() + this->Voxels[r] * this->Values);
    }
    return this->Faces;
  }

  void LoadFaces(const std::vector<float>& faces) override
  {
    this->Grid.LoadFaces(this->Unpack(faces));
  }
  /// The receivers are the subset.
  void SetReceivers(const std::vector<std::size_t>&) override {}
  bool Sweep(const std::function<bool(double)>& progress, SweepTally& tally) override
  {
    return this->Grid.Sweep(progress, tally);
  }
  void ChainFaces() override
  {
    std::vector<float> faces;
    this->StoreFaces(faces);
    this->LoadFaces(faces);
  }
  void StoreFaces(std::vector<float>& faces) override
  {
    this->Grid.StoreFaces(this->Scratch);
    faces = this->Pack(this->Scratch);
  }
  void StoreOutputs(SweepOutputs& outputs) override { this->Grid.StoreOutputs(outputs); }
  std::string GetDeviceDescription() const override { return this->Grid.GetDeviceDescription(); }

private:
  SweepOperator& Grid;
  const std::vector<std::size_t>& Voxels;
  std::vector<float> Faces;
  std::vector<float> Scratch;
  const std::size_t Values;
};

/// The flat solve of one medium: the voxels are the receivers.
class FlatRun
{
public:
  FlatRun(const Medium& medium, const SolverSettings& settings,
    const FlatSolver::ProgressCallback& progress, const SweepOperatorFactory& factory)
    : Started(Clock::now())
    , Settings(settings)
    , Factory(factory)
    , Grid(medium, settings.FrameBufferSize, CellOptions(settings),
        UsesDirectLight(settings, AnalyseEffects(medium)), settings.GetGatherSchedule())
    , Plan(progress)
    , Contraction(Relaxation::ExpectContraction(settings, medium))
  {
  }

  /// Run to convergence; false when aborted.
  bool Run(SolverResult& result)
  {
    const Medium& medium = this->Grid.TheMedium;
    const std::size_t voxels = medium.GetNumberOfVoxels();
    // Only scattering voxels need relaxing: every other voxel's faces are its own Q e.
    const std::vector<std::size_t> scattering = this->Settings.Shortcuts.ScatteringReceivers
      ? ScatteringVoxels(medium)
      : std::vector<std::size_t>();
    const bool subset = RelaxScatteringOnly(this->Settings, scattering.size(), voxels);
    // After a subset's relaxation, a pass of every voxel, or of every non-empty one.
    const std::vector<std::size_t> gathered = subset && !this->Settings.IncidentRadiationEverywhere
      ? NonEmptyVoxels(medium)
      : std::vector<std::size_t>();
    const std::size_t relaxed = subset ? scattering.size() : voxels;
    const std::size_t passed = !subset ? 0 : (gathered.empty() ? voxels : gathered.size());
    this->PlanRun(relaxed, passed);
    RelaxationStep tables = Discretisation::SetupRow(RelaxationStep::Kind::Setup, 0);
    tables.Seconds = std::chrono::duration<double>(Clock::now() - this->Started).count();
    if (!this->Grid.MakeOperator(
          this->Factory, this->Plan.ReportStep(this->Setup, 0.0), this->Settings.Processes))
    {
      return false;
    }
    result.Setup.assign(1, tables);
    this->Grid.AppendSetupRows(0, result.Setup);
    this->SetSweepWork(relaxed, passed);
    std::vector<float> faces;
    this->Grid.SourceFaces(faces);
    if (subset && !this->RelaxSubset(scattering, gathered, faces, result))
    {
      return false;
    }
    if (!subset && !this->Relax(faces, result))
    {
      return false;
    }
    SweepOperator& sweep = this->Grid.GetOperator();
    SweepOutputs outputs;
    sweep.StoreOutputs(outputs);
    result.TakeOutputs(std::move(outputs), medium.GetNumberOfChannels());
    this->Grid.ToVoxelMeans(result.IncidentRadiationComputed, result.IncidentRadiation);
    this->Grid.AddUnrelaxedFaces(result.Faces);
    result.Direct = DescribeDirectPass(this->Grid.GetDirectLight());
    result.SmallestTransportCorrection = this->Grid.GetBalance().SmallestCorrection;
    result.LargestTransportCorrection = this->Grid.GetBalance().LargestCorrection;
    result.Device = sweep.GetDeviceDescription();
    result.Iterations = static_cast<int>(result.Steps.size());
    result.Converged = result.Residual < this->Settings.ConvergenceTolerance;
    HierarchyLevel cells;
    cells.Extent = medium.GetExtent();
    cells.Spacing = medium.GetSpacing();
    cells.IsLeaf.assign(voxels, 1);
    cells.RefinedBy.assign(voxels, 0);
    cells.Radiosity = result.Radiosity;
    result.Hierarchy.assign(1, std::move(cells));
    return true;
  }

private:
  static CellModelOptions CellOptions(const SolverSettings& settings)
  {
    CellModelOptions options;
    options.PhaseEverywhere = !settings.Shortcuts.IsotropicPhase;
    options.ShadeAllFaces = !settings.Shortcuts.IsotropicThinVoxels;
    return options;
  }

  /// The phases of the run: the operator and its transport balance, the relaxation of @p relaxed
  /// receivers, the pass after it of @p passed receivers (0: none).
  void PlanRun(std::size_t relaxed, std::size_t passed)
  {
    const double sweeps =
      relaxed > 0 ? Relaxation::ExpectRelaxationSweeps(this->Settings, this->Contraction) : 0.0;
    this->Setup = this->Plan.AddPhase(1.0, this->Grid.EstimateSetupWork());
    if (this->Settings.Processes)
    {
      this->Plan.DeferAborts(this->Setup);
    }
    this->Relaxing = this->Plan.AddPhase(sweeps, 0.0);
    this->Pass = this->Plan.AddPhase(passed > 0 ? 1.0 : 0.0, 0.0);
    this->SetSweepWork(relaxed, passed);
  }

  /// The work of a sweep of the relaxation and of the pass, as the operator gathers them once it
  /// is made (it may gather more voxels than asked for).
  void SetSweepWork(std::size_t relaxed, std::size_t passed)
  {
    this->Plan.SetStepCost(this->Relaxing, this->Grid.EstimateSweepWork(relaxed));
    this->Plan.SetStepCost(this->Pass, this->Grid.EstimateSweepWork(passed));
  }

  RelaxationStep Row(std::size_t receivers) const
  {
    RelaxationStep row;
    row.Elements = receivers;
    row.Rays = receivers * this->Grid.Tables.GetNumberOfPixels();
    return row;
  }

  /// Relax @p sweep from @p faces (@p emission: its sweep of zero faces, empty: unknown; @p
  /// packing: the voxels of its faces, null: all); the steps, residual and acceleration go into @p
  /// result.
  bool RunRelaxation(SweepOperator& sweep, std::vector<float> emission, std::vector<float> faces,
    std::size_t receivers, const std::vector<std::size_t>* packing, SolverResult& result)
  {
    const Relaxation::Method method = Relaxation::Choose(this->Settings);
    const Relaxation::Progress progress = { this->Plan, this->Relaxing,
      this->Settings.ConvergenceTolerance, this->Contraction };
    Relaxation relaxation(
      sweep, std::move(emission), this->Settings, progress, this->Row(receivers));
    std::unique_ptr<DiffusionPreconditioner> diffusion;
    if (method != Relaxation::Method::Jacobi && Relaxation::UsesDiffusion(this->Settings))
    {
      diffusion = std::make_unique<DiffusionPreconditioner>(this->Grid.TheMedium, this->Grid.Cell);
      if (packing)
      {
        diffusion->SetPacking(*packing);
      }
      relaxation.SetPreconditioner(diffusion.get());
    }
    if (!relaxation.Run(std::move(faces), method))
    {
      return false;
    }
    this->Plan.Complete(this->Relaxing);
    result.Steps = std::move(relaxation.GetSteps());
    result.Residual = relaxation.GetResidual();
    result.Accelerated = relaxation.UsedGmres();
    result.Preconditioned = result.Accelerated && diffusion;
    return true;
  }

  /// Every voxel a receiver.
  bool Relax(const std::vector<float>& faces, SolverResult& result)
  {
    return this->RunRelaxation(this->Grid.GetOperator(), faces, faces,
      this->Grid.TheMedium.GetNumberOfVoxels(), nullptr, result);
  }

  /// Only @p scattering relaxed, then one pass of @p gathered (empty: every voxel) from their
  /// faces: G, absorbed power and escape everywhere, the operator's outputs.
  bool RelaxSubset(const std::vector<std::size_t>& scattering,
    const std::vector<std::size_t>& gathered, std::vector<float> faces, SolverResult& result)
  {
    const Medium& medium = this->Grid.TheMedium;
    SweepOperator& sweep = this->Grid.GetOperator();
    if (!scattering.empty())
    {
      ReceiverSubsetSweep subset(sweep, scattering, faces, medium.GetNumberOfChannels());
      // The subset's sweep of zero faces is not its Q e: the fixed voxels' light is in it.
      if (!this->RunRelaxation(subset, std::vector<float>(), subset.Pack(faces), scattering.size(),
            &scattering, result))
      {
        return false;
      }
      std::vector<float> relaxed;
      subset.StoreFaces(relaxed);
      faces = subset.Unpack(relaxed);
    }
    if (!this->Settings.IncidentRadiationEverywhere)
    {
      result.IncidentRadiationComputed.assign(medium.GetNumberOfVoxels(), 0);
      for (std::size_t v : gathered)
      {
        result.IncidentRadiationComputed[v] = 1;
      }
    }
    // G of the relaxed voxels, for what the pass changes.
    SweepOutputs outputs;
    if (!scattering.empty())
    {
      sweep.StoreOutputs(outputs);
    }
    const std::vector<float> relaxed = std::move(outputs.IncidentRadiation);
    sweep.SetReceivers(gathered);
    sweep.LoadFaces(faces);
    const Clock::time_point start = Clock::now();
    SweepTally tally;
    if (!sweep.Sweep(this->Plan.ReportStep(this->Pass, 0.0), tally))
    {
      return false;
    }
    RelaxationStep pass =
      this->Row(gathered.empty() ? medium.GetNumberOfVoxels() : gathered.size());
    pass.Type = RelaxationStep::Kind::Gather;
    pass.Step = static_cast<int>(result.Steps.size()) + 1;
    pass.SetWork(tally);
    pass.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
    // The update of the relaxed voxels only: the others are evaluated here for the first time.
    sweep.StoreOutputs(outputs);
    const std::vector<float>& passed = outputs.Faces;
    const std::size_t channels = static_cast<std::size_t>(medium.GetNumberOfChannels());
    const std::size_t values = FaceCount * channels;
    SweepTally change;
    for (std::size_t v : scattering)
    {
      change.AddIncident(relaxed.data() + v * channels,
        outputs.IncidentRadiation.data() + v * channels, channels, 1.0);
      for (std::size_t n = v * values; n < (v + 1) * values; ++n)
      {
        if (passed[n] > 0.0f)
        {
          pass.MaxUpdate =
            std::max<double>(pass.MaxUpdate, std::fabs(passed[n] - faces[n]) / passed[n]);
        }
      }
    }
    pass.Change = change.GetRelativeIncidentChange();
    result.GatherChange = pass.Change;
    result.Steps.push_back(pass);
    if (scattering.empty())
    {
      result.Residual = 0.0; // one transport pass: nothing to iterate
    }
    return true;
  }

  const Clock::time_point Started; ///< before the grid's tables
  const SolverSettings& Settings;
  const SweepOperatorFactory& Factory;
  Discretisation Grid;
  ProgressPlan Plan;
  const double Contraction; ///< of the update per sweep, expected before the first
  ProgressPlan::Phase Setup = 0;
  ProgressPlan::Phase Relaxing = 0;
  ProgressPlan::Phase Pass = 0;
};
} // namespace

SolverResult::DirectPass DescribeDirectPass(const DirectLight* light)
{
  SolverResult::DirectPass pass;
  if (light)
  {
    pass.Ran = true;
    pass.Emitters = light->GetNumberOfEmitters();
    pass.RaysPerReceiver = light->GetRaysPerReceiver();
    pass.Seconds = light->GetSeconds();
    pass.SmallestCorrection = light->GetSmallestCorrection();
    pass.LargestCorrection = light->GetLargestCorrection();
    pass.Lobes = light->GetNumberOfLobes();
    pass.SmallestLobeCorrection = light->GetSmallestLobeCorrection();
    pass.LargestLobeCorrection = light->GetLargestLobeCorrection();
  }
  return pass;
}

void RelaxationStep::SetWork(const SweepTally& tally)
{
  this->VoxelSteps = tally.VoxelSteps;
  this->ExchangeSeconds = tally.ExchangeSeconds;
  this->ExchangedBytes = tally.ExchangedBytes;
  this->LoadImbalance =
    tally.MeanGatherSeconds > 0.0 ? tally.SlowestGatherSeconds / tally.MeanGatherSeconds : 1.0;
}

const char* RelaxationStep::GetKindName(Kind kind)
{
  switch (kind)
  {
    case Kind::Krylov:
      return "Krylov";
    case Kind::Gather:
      return "Gather";
    case Kind::Setup:
      return "Setup";
    case Kind::Balance:
      return "Balance";
    case Kind::DirectLight:
      return "DirectLight";
    default:
      return "Jacobi";
  }
}

void EstimateErrors(std::vector<RelaxationStep>& steps)
{
  using Kind = RelaxationStep::Kind;
  // The contraction of the Jacobi sweeps, from the ratios of consecutive changes in a series.
  double rho = INFINITY;
  double lastRatio = INFINITY;
  std::size_t seriesStart = 0;
  for (std::size_t n = 0; n < steps.size(); ++n)
  {
    RelaxationStep& step = steps[n];
    const RelaxationStep* previous = n > 0 ? &steps[n - 1] : nullptr;
    const bool continues = previous && previous->Type == step.Type && previous->Level == step.Level;
    seriesStart = continues ? seriesStart : n;
    step.ErrorEstimate = 1.0;
    if (step.Type == Kind::Krylov)
    {
      if (step.MaxUpdate == 0.0)
      {
        step.ErrorEstimate = 0.0;
      }
      else if (continues && previous->MaxUpdate > step.MaxUpdate)
      {
        const double fall = step.MaxUpdate / previous->MaxUpdate;
        step.ErrorEstimate = std::min(1.0, step.MaxUpdate * fall / (1.0 - fall));
      }
      continue;
    }
    if (step.Change == 0.0)
    {
      step.ErrorEstimate = 0.0; // a fixed point: nothing changes any more
      continue;
    }
    if (step.Type == Kind::Jacobi && continues && n >= seriesStart + 2)
    {
      const double ratio = step.Change / previous->Change;
      rho = n >= seriesStart + 3 ? std::max(ratio, lastRatio) : ratio;
      lastRatio = ratio;
    }
    if (rho < 1.0)
    {
      step.ErrorEstimate = std::min(1.0, step.Change * rho / (1.0 - rho));
    }
  }
}

void SolverResult::TakeOutputs(SweepOutputs&& outputs, int channels)
{
  this->Channels = channels;
  this->Faces = std::move(outputs.Faces);
  this->Radiosity = std::move(outputs.Radiosity);
  this->IncidentRadiation = std::move(outputs.IncidentRadiation);
  this->AbsorbedPowerDensity = std::move(outputs.AbsorbedPowerDensity);
  this->EmittedPower.assign(channels, 0.0);
  this->AbsorbedPower.assign(channels, 0.0);
  this->EscapedPower.assign(channels, 0.0);
  for (std::size_t n = 0; n < outputs.Emitted.size(); ++n)
  {
    this->EmittedPower[n % channels] += outputs.Emitted[n];
    this->AbsorbedPower[n % channels] += outputs.Absorbed[n];
    this->EscapedPower[n % channels] += outputs.Escaped[n];
  }
}

FlatSolver::FlatSolver(const Medium& medium, const SolverSettings& settings)
  : TheMedium(medium)
  , Settings(settings)
{
}

bool FlatSolver::Solve(
  SolverResult& result, const ProgressCallback& progress, const SweepOperatorFactory& backend) const
{
  const auto solve = [&](const Medium& medium, SolverResult& computed)
  {
    bool finished = false;
    // ParaView's VTK defaults to the Sequential SMP backend; the relaxation needs every core.
    const vtkSMPTools::Config threads(this->Settings.NumberOfThreads, "STDThread", false);
    vtkSMPTools::LocalScope(threads,
      [&]() { finished = FlatRun(medium, this->Settings, progress, backend).Run(computed); });
    return finished;
  };
  return SolveWithEffects(this->TheMedium, this->Settings, result, solve);
}

std::size_t FlatSolver::EstimateMemory(const Medium& medium, const SolverSettings& settings)
{
  const std::size_t values = medium.GetNumberOfVoxels() * medium.GetNumberOfChannels();
  const std::size_t pixels =
    6 * static_cast<std::size_t>(settings.FrameBufferSize) * settings.FrameBufferSize;
  const std::array<int, 3>& e = medium.GetExtent();
  const std::size_t templateSteps = pixels * (e[0] + e[1] + e[2]);
  const std::size_t threads = 64; // generous bound on the per-thread gather buffers
  // The transport balance keeps a full-size accumulator per thread that runs.
  const std::size_t balanceThreads = settings.NumberOfThreads > 0
    ? static_cast<std::size_t>(settings.NumberOfThreads)
    : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t krylov = static_cast<std::size_t>(settings.KrylovDimension + 3) * FaceCount *
    sizeof(double); // GMRES basis and solution
  return values *
    (3 * sizeof(float)                         // the medium
      + krylov + 2 * FaceCount * sizeof(float) // previous and new faces
      + 3 * sizeof(float)                      // radiosity, G, absorbed density
      + 3 * sizeof(double))                    // per-voxel energy tallies
    + templateSteps * sizeof(TraversalStep) + pixels * (sizeof(CubePixel) + sizeof(PixelWalk)) +
    threads * pixels * medium.GetNumberOfChannels() * 5 * sizeof(float) +
    EstimateTransportBalanceMemory(values * FaceCount, balanceThreads) +
    // The coarse levels, and the backward pass's sums of their radiances per thread.
    GatherPyramid::EstimateMemory(medium, settings.GetGatherSchedule()) * (1 + balanceThreads) +
    (UsesDirectLight(settings, AnalyseEffects(medium)) ? DirectLight::EstimateMemory(medium) +
          values * 3 * sizeof(float) // + the medium without Source
                                                       : 0);
}

} // namespace globalcube
