// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Relaxation.h
 * The relaxation of the global cube's fixed point S = Q e + K S over a sweep operator (one sweep
 * computes the right-hand side): Jacobi sweeps (paper eq. 21), or GMRES(m) on (I - K) S = Q e
 * with the sweep as its operator, optionally preconditioned by diffusion synthetic acceleration
 * (DiffusionPreconditioner.h). The flat solver relaxes the voxels, the hierarchical solver its
 * leaf elements after each refinement.
 */
#ifndef globalcube_Relaxation_h
#define globalcube_Relaxation_h

#include "FlatSolver.h"
#include "ProgressPlan.h"

#include <cmath>

namespace globalcube
{
class DiffusionPreconditioner;

class Relaxation
{
public:
  /**
   * Where a relaxation reports its progress: its sweeps are steps of Phase in Plan, after the
   * steps the phase has done. The sweeps still to come are forecast down to Tolerance (a phase may
   * span several relaxations, each to its own tolerance), at the contraction of the update per
   * sweep Contraction until the relaxation observes its own.
   */
  struct Progress
  {
    ProgressPlan& Plan;
    ProgressPlan::Phase Phase;
    double Tolerance;
    double Contraction;
  };

  /**
   * Relax @p sweep, whose sweep of zero faces is @p emission (Q e where every voxel is a
   * receiver; empty: unknown, GMRES then sweeps zero faces for it). Every sweep adds a row to the
   * steps, a copy of @p row with its step number (after @p firstStep), voxel steps, seconds and
   * update, and reports to @p progress.
   */
  Relaxation(SweepOperator& sweep, std::vector<float> emission, const SolverSettings& settings,
    const Progress& progress, const RelaxationStep& row, int firstStep = 0);

  /// Precondition GMRES with @p preconditioner (null: none; it must outlive the relaxation).
  void SetPreconditioner(const DiffusionPreconditioner* preconditioner)
  {
    this->Preconditioner = preconditioner;
  }

  /// How a relaxation runs.
  enum class Method
  {
    Jacobi,
    Gmres,
    /// Jacobi sweeps while every two shrink the update by AutoContraction^2 or more, then GMRES
    /// from where they got (Auto acceleration: Jacobi is the fastest where it converges quickly).
    JacobiThenGmres
  };
  /// The method of @p settings' acceleration.
  static Method Choose(const SolverSettings& settings);
  /// Whether @p settings' acceleration preconditions GMRES by diffusion where it can.
  static bool UsesDiffusion(const SolverSettings& settings);
  /// The largest update ratio per Jacobi sweep (judged over two) that Auto keeps sweeping at:
  /// Jacobi then gains a decade in 3.3 sweeps, about what diffusion-preconditioned GMRES needs in
  /// thick media (docs/benchmarks.md, `bench albedo`).
  static constexpr double AutoContraction = 0.5;

  /**
   * The contraction of the update per sweep to expect of @p settings' method on @p medium before
   * any sweep: no more than the medium's largest albedo (a sweep re-emits at most that share of
   * the change of the light it collides), and no more than AutoContraction where GMRES may run
   * (Auto leaves Jacobi where it is slower).
   */
  static double ExpectContraction(const SolverSettings& settings, const Medium& medium);
  /// The sweeps still needed after one whose update was @p update to bring it below @p tolerance
  /// at @p contraction per sweep.
  static double ExpectSweeps(double update, double tolerance, double contraction);
  /// The sweeps a relaxation to @p settings' tolerance is expected to need at @p contraction: the
  /// first, which changes every face it lights by about 100%, and those after it.
  static double ExpectRelaxationSweeps(const SolverSettings& settings, double contraction);

  /// Relax from @p faces until the update is below the tolerance (or MaximumIterations sweeps);
  /// false when aborted. The operator then holds the last sweep's outputs.
  bool Run(std::vector<float> faces, Method method);
  /// Whether the relaxation ran GMRES.
  bool UsedGmres() const { return this->RanGmres; }

  std::vector<RelaxationStep>& GetSteps() { return this->Steps; }
  /// The last sweep's largest relative update.
  double GetResidual() const { return this->Residual; }
  /// The contraction of the update per sweep last observed (or the one expected).
  double GetContraction() const { return this->Contraction; }

private:
  bool Sweep(double& maxUpdate);
  /// The sweeps of the progress phase from the updates so far (after each sweep's is final).
  void ForecastSweeps();
  /// Jacobi sweeps; with @p untilSlow, only while they converge fast (then SwitchToGmres is set).
  bool Jacobi(bool untilSlow = false);
  bool Gmres(std::vector<float>& faces);
  bool ApplyK(const std::vector<float>& v, std::vector<float>& swept, std::vector<double>& out);

  SweepOperator& Operator;
  const DiffusionPreconditioner* Preconditioner = nullptr;
  std::vector<float> Emission; ///< the sweep of zero faces, for ApplyK
  const SolverSettings& Settings;
  const Progress Reporting;
  const double FirstSweep; ///< the progress phase's steps done before this relaxation
  const RelaxationStep Row;
  const int FirstStep;
  std::vector<RelaxationStep> Steps;
  double Residual = INFINITY;
  bool RanGmres = false;
  bool SwitchToGmres = false;
  /// The kind of the sweeps now run (RelaxationStep::Type).
  RelaxationStep::Kind SweepKind = RelaxationStep::Kind::Jacobi;
  double Contraction;
};

} // namespace globalcube

#endif
