// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FlatSolver.h
 * The flat (non-hierarchical) global cube on the CPU: Jacobi relaxation (paper eq. 21) of the
 * per-face voxel radiances, every sweep gathering the whole grid into the six R x R frusta of every
 * voxel with exact voxel traversal, threaded with vtkSMPTools.
 */
#ifndef globalcube_FlatSolver_h
#define globalcube_FlatSolver_h

#include "Medium.h"
#include "SweepOperator.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace globalcube
{

struct SolverSettings
{
  int FrameBufferSize = 16;           ///< R: pixels per cube face edge
  double ConvergenceTolerance = 1e-4; ///< stop when the largest relative face update is below
  int MaximumIterations = 1000;       ///< relaxation sweeps at most
  int NumberOfThreads = 0;            ///< 0: all cores
  /// How the relaxation converges. Jacobi: plain sweeps, the error shrinks by about the albedo
  /// per sweep. Krylov: GMRES(KrylovDimension) with the sweep as its operator, for high albedo.
  /// Auto: Krylov where some albedo is 0.5 or more, else Jacobi.
  enum class AccelerationType
  {
    Auto,
    Jacobi,
    Krylov
  };
  AccelerationType Acceleration = AccelerationType::Auto;
  int KrylovDimension = 20;
};

/// One relaxation sweep, a row of the convergence table (the paper's Table 1).
struct RelaxationStep
{
  int Level = 0;
  int Step = 0;
  std::size_t Elements = 0; ///< receivers gathered
  std::size_t Rays = 0;     ///< Elements x 6 R^2
  double VoxelSteps = 0.0;  ///< voxels composited along all rays
  double Seconds = 0.0;
  /// Largest relative change of a face value in this sweep; for the sweeps inside a GMRES cycle,
  /// GMRES's estimate of the residual relative to the emission.
  double MaxUpdate = 0.0;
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
  int Iterations = 0;
  double Residual = 0.0;
  bool Converged = false;
  bool Accelerated = false; ///< GMRES was used
  double Seconds = 0.0;
  /// Energy balance per channel: emitted = absorbed + escaped up to the discretisation.
  std::vector<double> EmittedPower;
  std::vector<double> AbsorbedPower;
  std::vector<double> EscapedPower;
};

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
