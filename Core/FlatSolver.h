// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlatSolver.h
 * The flat (non-hierarchical) global cube on the CPU: Jacobi relaxation (paper eq. 21) of the
 * per-face voxel radiances, every sweep gathering the whole grid into the six R x R frusta of every
 * voxel with exact voxel traversal, threaded with vtkSMPTools.
 */
#ifndef globalcube_FlatSolver_h
#define globalcube_FlatSolver_h

#include "GatherPyramid.h"
#include "Medium.h"
#include "Settings.h"
#include "SweepOperator.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace globalcube
{
class Distribution;

struct SolverSettings
{
  int FrameBufferSize = defaults::FrameBufferSize; ///< R: pixels per cube face edge
  /// Stop when the largest relative face update is below.
  double ConvergenceTolerance = defaults::ConvergenceTolerance;
  int MaximumIterations = defaults::MaximumIterations; ///< relaxation sweeps at most
  int NumberOfThreads = 0;                             ///< 0: all cores
  /// How the relaxation converges (Settings.h). Krylov runs GMRES(KrylovDimension); Diffusion
  /// preconditions it with DiffusionPreconditioner.h, for high albedo in optically thick media;
  /// Auto is Relaxation::Method::JacobiThenGmres.
  using AccelerationType = globalcube::Acceleration;
  AccelerationType Acceleration = AccelerationType::Auto;
  int KrylovDimension = defaults::KrylovDimension;
  using DirectLightingType = globalcube::DirectLighting;
  DirectLightingType DirectLight = DirectLightingType::Auto;

  /// The multi-level gather (GatherPyramid.h): levels of cells a ray samples, the voxels counted
  /// (1: single-level), and the pixel footprints per coarse cell where it starts sampling one.
  int GatherLevels = defaults::GatherLevels;
  double GatherFootprint = defaults::GatherFootprint;

  /// The hierarchy (HierarchicalSolver.h): levels M above the voxels; 0 is the flat solve.
  int HierarchyLevels = defaults::HierarchyLevels;
  /// Static oracle: refine a cluster where an emission detail inside it exceeds this fraction of
  /// the largest Source, or an opacity detail exceeds this opacity.
  double EmissionThreshold = defaults::EmissionThreshold;
  double OpacityThreshold = defaults::OpacityThreshold;
  /// Dynamic oracle: refine a cluster whose face values differ by more than this fraction of the
  /// scene's radiosity range (the largest minus the smallest face value, per channel).
  double RadiosityThreshold = defaults::RadiosityThreshold;
  /// R at level m (index m); missing or 0: FrameBufferSize / 2^m, at least 2 (the paper's
  /// 64 / 32 / 16).
  std::vector<int> LevelFrameBufferSizes;
  /// Sweeps of every voxel from the hierarchy's converged light at the end (the final gather; at
  /// least 1): each brings the answer closer to the flat fixed point, at the cost of one flat
  /// sweep.
  int FinalGathers = defaults::FinalGathers;
  /**
   * The shortcuts of the effects analysis (Effects.h): each skips work that the data do not
   * need and gives the full model's answer there. All on by default; off runs the full model
   * (for comparison: the tests and `bench effects`).
   */
  struct EffectShortcuts
  {
    /// Three identical channels are solved as one.
    bool GrayChannels = true;
    /// Only voxels that scatter gather in the relaxation (the others' faces are fixed at Q e);
    /// one pass of every voxel at the end gives G, absorbed power and escape everywhere.
    /// Flat runs where at least a fifth of the voxels do not scatter (Effects.h).
    bool ScatteringReceivers = true;
    /// Optically thin voxels keep one isotropic incident value, only thick ones six per-face
    /// values (CPU backend; the OpenGL backend always applies it).
    bool IsotropicThinVoxels = true;
    /// The phase tables only where an Anisotropy is non-zero (CPU backend).
    bool IsotropicPhase = true;
  };
  EffectShortcuts Shortcuts;
  /// The processes the sweeps are divided among (DistributedSweep.h); null: this one alone.
  const Distribution* Processes = nullptr;
  /// Where only scattering voxels relax: also gather G in empty voxels (sigma_t = 0) at the end.
  /// Off, their IncidentRadiation is not computed (0; SolverResult::IncidentRadiationComputed).
  bool IncidentRadiationEverywhere = true;

  /// The multi-level gather's schedule.
  GatherSchedule GetGatherSchedule() const
  {
    GatherSchedule schedule;
    schedule.Levels = this->GatherLevels;
    schedule.Footprint = this->GatherFootprint;
    return schedule;
  }

  /// The R of level @p level.
  int GetLevelFrameBufferSize(int level) const
  {
    if (level < static_cast<int>(this->LevelFrameBufferSizes.size()) &&
      this->LevelFrameBufferSizes[level] > 0)
    {
      return this->LevelFrameBufferSizes[level];
    }
    const int halved = this->FrameBufferSize >> level;
    return halved >= 2 ? halved : (this->FrameBufferSize < 2 ? this->FrameBufferSize : 2);
  }
};

/// One relaxation sweep, or one part of the setup before the first: a row of the convergence
/// table (the paper's Table 1).
struct RelaxationStep
{
  /**
   * A sweep of a Jacobi relaxation (or the Jacobi sweep that starts a GMRES cycle), a sweep of
   * GMRES's Krylov space, or a gather of every voxel from a relaxed subset (the hierarchy's final
   * gathers, the flat solve's pass after relaxing its scattering voxels). The setup's rows: the
   * pixel, traversal and phase tables and the cell model of every level, with a hierarchical
   * run's medium pyramid and element tree (Setup); a level's transport-balance backward pass
   * (Balance); its direct pass (DirectLight). A setup row has Step 0 and no MaxUpdate, Change or
   * ErrorEstimate (NaN).
   */
  enum class Kind
  {
    Jacobi,
    Krylov,
    Gather,
    Setup,
    Balance,
    DirectLight
  };
  static const char* GetKindName(Kind kind);

  Kind Type = Kind::Jacobi;
  int Level = 0;
  int Step = 0;
  std::size_t Elements = 0; ///< receivers gathered
  std::size_t Rays = 0;     ///< Elements x 6 R^2
  double VoxelSteps = 0.0;  ///< voxels composited along all rays
  double Seconds = 0.0;
  /// Divided among processes: the seconds and bytes of this process's exchange of the new faces,
  /// and the slowest process's seconds gathering its share over the mean (SweepTally); 0, 0, 1
  /// in one process.
  double ExchangeSeconds = 0.0;
  double ExchangedBytes = 0.0;
  double LoadImbalance = 1.0;
  /// VoxelSteps and the exchange's figures from @p tally.
  void SetWork(const SweepTally& tally);
  /// Largest relative change of a face value in this sweep; for the sweeps inside a GMRES cycle,
  /// GMRES's estimate of the residual relative to the emission.
  double MaxUpdate = 0.0;
  /**
   * The share of the light this step moved: the change of G relative to G over its receivers
   * (sum of |Delta G| over sum of G, each weighted by its cell's volume; SweepTally), which does
   * not see dark faces as MaxUpdate does. For the Jacobi sweep that starts a GMRES cycle, the
   * change of the faces relative to them (2-norm: the relative residual); NaN for the sweeps of
   * the Krylov space, whose G belong to basis vectors, not to iterates.
   */
  double Change = 0.0;
  /**
   * What a user can act on: an estimate of the relative error of G that the relaxation leaves
   * after this step, Change rho / (1 - rho) for the contraction rho of the Jacobi sweeps
   * (geometric convergence: the distance to the fixed point is at most that). rho is the larger of
   * the last two ratios of consecutive changes in a series of Jacobi sweeps of one level, the
   * first sweep of a series (a jump from a start or a refinement) left out; at most 1, and 1
   * while no such ratio is below 1. For the gathers that end a run it estimates their remaining
   * distance to the flat solve. The sweeps of a Krylov space carry GMRES's estimate of the
   * residual relative to the emission, extrapolated as it falls.
   */
  double ErrorEstimate = 1.0;
};

/// Fill in the ErrorEstimate of every step.
void EstimateErrors(std::vector<RelaxationStep>& steps);

/// One level of the element hierarchy as the run left it (the filter's output port 1).
struct HierarchyLevel
{
  std::array<int, 3> Extent = { 0, 0, 0 };
  std::array<double, 3> Spacing = { 1.0, 1.0, 1.0 };
  std::vector<std::uint8_t> IsLeaf;    ///< per cell: 1 where the cell is a receiving element
  std::vector<std::uint8_t> RefinedBy; ///< per cell: 0 not refined, 1 static, 2 dynamic, 3 both
  std::vector<float> Radiosity;        ///< per cell and channel
};

struct SolverResult
{
  int Channels = 1;
  std::string Device; ///< where the sweeps ran (SweepOperator::GetDeviceDescription)
  /// Per voxel, face and channel: Faces[(voxel * 6 + face) * Channels + channel].
  std::vector<float> Faces;
  /// Per voxel and channel: mean outgoing radiance S, incident radiation G, absorbed power density.
  std::vector<float> Radiosity;
  std::vector<float> IncidentRadiation;
  std::vector<float> AbsorbedPowerDensity;
  std::vector<RelaxationStep> Steps;
  /// The setup's rows (RelaxationStep::Kind Setup, Balance, DirectLight) in the order they ran,
  /// all before the first of Steps. With Steps they account for Seconds but for the effects'
  /// analysis and the outputs' copies around them.
  std::vector<RelaxationStep> Setup;
  /// Level m at index m; the flat solve has one level, every voxel a leaf.
  std::vector<HierarchyLevel> Hierarchy;
  int Iterations = 0;
  double Residual = 0.0;
  bool Converged = false;
  bool Accelerated = false;    ///< GMRES was used
  bool Preconditioned = false; ///< by diffusion synthetic acceleration
  double ErrorEstimate = 1.0;  ///< the last step's (RelaxationStep::ErrorEstimate)
  /// The relative change of G (RelaxationStep::Change) from before the run's gathers of
  /// every voxel to its output; 0 where there are none.
  double GatherChange = 0.0;
  /// What the run simulated and skipped, and why (Effects.h).
  std::string Effects;
  /// Per voxel: 1 where IncidentRadiation was computed; empty: everywhere.
  std::vector<std::uint8_t> IncidentRadiationComputed;
  double Seconds = 0.0; ///< the whole solve's wall time
  /// Energy balance per channel: emitted = absorbed + escaped up to the discretisation.
  std::vector<double> EmittedPower;
  std::vector<double> AbsorbedPower;
  std::vector<double> EscapedPower;
  /// The range of the correction that makes the gather conservative (TransportBalance.h) on the
  /// grid of the outputs: how far from reciprocal the discretised transport is there.
  double SmallestTransportCorrection = 1.0;
  double LargestTransportCorrection = 1.0;
  /// The direct pass (DirectLight.h) of the finest grid, where it ran.
  struct DirectPass
  {
    bool Ran = false;
    std::size_t Emitters = 0;
    double RaysPerReceiver = 0.0;
    double Seconds = 0.0;
    double SmallestCorrection = 1.0;
    double LargestCorrection = 1.0;
    /// Values (voxel and channel) whose first scattering was gathered as a lobe
    /// (FirstScattering.h), and the range of the lobes' conservative factors.
    std::size_t Lobes = 0;
    double SmallestLobeCorrection = 1.0;
    double LargestLobeCorrection = 1.0;
  };
  DirectPass Direct;

  /// Faces, radiosity, G, absorbed power and the energy totals from the sweep that ends a run.
  void TakeOutputs(SweepOutputs&& outputs, int channels);
};

class DirectLight;
/// What a result records of a grid's direct pass (null: none ran).
SolverResult::DirectPass DescribeDirectPass(const DirectLight* light);

class FlatSolver
{
public:
  /// Called between batches with the estimated fraction done; return false to abort the run.
  using ProgressCallback = std::function<bool(double)>;

  FlatSolver(const Medium& medium, const SolverSettings& settings);

  /**
   * Run to convergence on @p backend (default: the CPU). Returns false (and leaves @p result
   * untouched) when aborted; a backend that cannot run the medium throws std::runtime_error.
   */
  bool Solve(SolverResult& result, const ProgressCallback& progress = ProgressCallback(),
    const SweepOperatorFactory& backend = SweepOperatorFactory()) const;

  /// Bytes the solver will allocate for this medium and these settings (checked before a run).
  static std::size_t EstimateMemory(const Medium& medium, const SolverSettings& settings);

private:
  const Medium& TheMedium;
  SolverSettings Settings;
};

} // namespace globalcube

#endif
