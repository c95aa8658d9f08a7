// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Relaxation.h
 * The relaxation of the global cube's fixed point S = Q e + K S over a sweep operator (one sweep
 * computes the right-hand side): Jacobi sweeps (paper eq. 21), or GMRES(m) on (I - K) S = Q e
 * with the sweep as its operator. The flat solver relaxes the voxels, the hierarchical solver its
 * leaf elements after each refinement.
 */
#ifndef globalcube_Relaxation_h
#define globalcube_Relaxation_h

#include "FlatSolver.h"

#include <cmath>

namespace globalcube
{

class Relaxation
{
public:
  /**
   * Relax @p sweep, whose sweep of zero faces is @p emission (Q e). Every sweep adds a row to the
   * steps, a copy of @p row with its step number (after @p firstStep), voxel steps, seconds and
   * update. @p progress gets the fraction of this relaxation done.
   */
  Relaxation(SweepOperator& sweep, std::vector<float> emission, const SolverSettings& settings,
    const FlatSolver::ProgressCallback& progress, const RelaxationStep& row, int firstStep = 0);

  /// Relax from @p faces until the update is below the tolerance (or MaximumIterations sweeps);
  /// false when aborted. The operator then holds the last sweep's outputs.
  bool Run(std::vector<float> faces, bool krylov);

  /// Whether Auto acceleration uses GMRES for this albedo (per voxel and channel).
  static bool UseKrylov(const SolverSettings& settings, const std::vector<float>& albedo);

  std::vector<RelaxationStep>& GetSteps() { return this->Steps; }
  /// The last sweep's largest relative update.
  double GetResidual() const { return this->Residual; }

private:
  bool Sweep(double& maxUpdate);
  void EstimateSweeps(double previous, double current);
  bool Jacobi();
  bool Gmres(std::vector<float>& faces);
  bool ApplyK(const std::vector<float>& v, std::vector<float>& swept, std::vector<double>& out);

  SweepOperator& Operator;
  const std::vector<float> Emission; ///< Q e per face, for ApplyK
  const SolverSettings& Settings;
  const FlatSolver::ProgressCallback& Progress;
  const RelaxationStep Row;
  const int FirstStep;
  std::vector<RelaxationStep> Steps;
  double Residual = INFINITY;
  double ExpectedSweeps = 1.0;
};

} // namespace globalcube

#endif
