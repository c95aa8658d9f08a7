// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ProgressPlan.h
 * The progress of a run in proportion to its work. A run is a list of phases -- building a grid's
 * operator with its transport balance, the relaxation sweeps of a level, the final gathers --
 * each a number of equal steps of an estimated cost in voxel steps (rays times the voxels a ray
 * is expected to cross, Discretisation::EstimateSweepWork). The fraction reported is the work
 * done over the work expected, whatever the order in which the phases run.
 *
 * How many steps a phase has (the sweeps a relaxation still needs) and what a step costs (the
 * leaves of the hierarchy) are re-estimated as the run goes on. A re-estimate leaves the fraction
 * where it is and spreads what is left of it over the work now expected to be left, so the
 * fraction never goes back and moves only with the work done; it is 1 once every step of every
 * phase is done (or a re-estimate leaves none to do).
 */
#ifndef globalcube_ProgressPlan_h
#define globalcube_ProgressPlan_h

#include <cstddef>
#include <functional>
#include <vector>

namespace globalcube
{

class ProgressPlan
{
public:
  /// Gets the fraction of the run done; returns false to abort the run.
  using Callback = std::function<bool(double)>;
  using Phase = std::size_t;

  /// Reports to @p report (empty: nowhere, never aborting).
  explicit ProgressPlan(Callback report);

  /// A phase of @p steps steps (a fraction of a step is allowed) of @p stepCost each.
  Phase AddPhase(double steps, double stepCost);
  /// Re-estimate how many steps @p phase has (no fewer than it has done).
  void SetSteps(Phase phase, double steps);
  /// Re-estimate the cost of each step of @p phase still to do.
  void SetStepCost(Phase phase, double stepCost);
  /// @p phase ends with the steps it has done.
  void Complete(Phase phase) { this->SetSteps(phase, this->GetStepsDone(phase)); }

  /**
   * @p stepsDone of the steps of @p phase are done, including the done fraction of the step under
   * way (at most its steps; progress never goes back): reports the run's fraction. Returns false
   * when the run is to abort.
   */
  bool Report(Phase phase, double stepsDone);
  /**
   * Reports of @p phase never abort: an abort asked for during it makes the next report of
   * another phase abort. The setup of a run divided among processes defers its aborts, so that
   * every process finishes it and meets the others in the first sweep, whose exchange carries
   * the abort to all of them.
   */
  void DeferAborts(Phase phase) { this->Phases[phase].DeferAborts = true; }
  /// What a sweep or pass reports its fraction done to, as step @p step (from 0) of @p phase.
  Callback ReportStep(Phase phase, double step);

  double GetSteps(Phase phase) const { return this->Phases[phase].Steps; }
  double GetStepsDone(Phase phase) const { return this->Phases[phase].StepsDone; }
  /// The fraction of the run done.
  double GetFraction() const;

private:
  struct PhaseWork
  {
    double Steps;
    double StepCost;
    double StepsDone;
    bool DeferAborts;
  };

  double GetWorkLeft() const;
  /// After a re-estimate: @p fraction, the fraction before it, stays, and the rest of the run's
  /// fraction is spread over the work now left.
  void Rebase(double fraction);

  Callback Reporter;
  std::vector<PhaseWork> Phases;
  double FractionAtRebase = 0.0;
  double WorkLeftAtRebase = 0.0;
  bool AbortDeferred = false;
};

} // namespace globalcube

#endif
