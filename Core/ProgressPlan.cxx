// SPDX-License-Identifier: BSD-3-Clause
#include "ProgressPlan.h"

#include <algorithm>
#include <utility>

namespace globalcube
{

ProgressPlan::ProgressPlan(Callback report)
  : Reporter(std::move(report))
{
}

ProgressPlan::Phase ProgressPlan::AddPhase(double steps, double stepCost)
{
  const double fraction = this->GetFraction();
  this->Phases.push_back({ std::max(0.0, steps), std::max(0.0, stepCost), 0.0, false });
  this->Rebase(fraction);
  return this->Phases.size() - 1;
}

void ProgressPlan::SetSteps(Phase phase, double steps)
{
  const double fraction = this->GetFraction();
  PhaseWork& work = this->Phases[phase];
  work.Steps = std::max(steps, work.StepsDone);
  this->Rebase(fraction);
}

void ProgressPlan::SetStepCost(Phase phase, double stepCost)
{
  const double fraction = this->GetFraction();
  this->Phases[phase].StepCost = std::max(0.0, stepCost);
  this->Rebase(fraction);
}

bool ProgressPlan::Report(Phase phase, double stepsDone)
{
  PhaseWork& work = this->Phases[phase];
  work.StepsDone = std::max(work.StepsDone, std::min(stepsDone, work.Steps));
  const bool going = !this->Reporter || this->Reporter(this->GetFraction());
  if (work.DeferAborts)
  {
    this->AbortDeferred = this->AbortDeferred || !going;
    return true;
  }
  return going && !this->AbortDeferred;
}

ProgressPlan::Callback ProgressPlan::ReportStep(Phase phase, double step)
{
  return [this, phase, step](double fraction) { return this->Report(phase, step + fraction); };
}

double ProgressPlan::GetFraction() const
{
  if (!(this->WorkLeftAtRebase > 0.0))
  {
    return this->FractionAtRebase;
  }
  const double left = this->GetWorkLeft();
  if (!(left > 0.0))
  {
    return 1.0;
  }
  const double done = (this->WorkLeftAtRebase - left) / this->WorkLeftAtRebase;
  return std::min(1.0, this->FractionAtRebase + (1.0 - this->FractionAtRebase) * done);
}

double ProgressPlan::GetWorkLeft() const
{
  double left = 0.0;
  for (const PhaseWork& work : this->Phases)
  {
    left += (work.Steps - work.StepsDone) * work.StepCost;
  }
  return left;
}

void ProgressPlan::Rebase(double fraction)
{
  const double left = this->GetWorkLeft();
  // A re-estimate that leaves no work ends the run's work (before any work, it is only planning).
  this->FractionAtRebase = left > 0.0 || !(this->WorkLeftAtRebase > 0.0) ? fraction : 1.0;
  this->WorkLeftAtRebase = left;
}

} // namespace globalcube
