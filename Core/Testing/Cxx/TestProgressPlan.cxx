// SPDX-License-Identifier: BSD-3-Clause
// The progress of a run (ProgressPlan.h): the fraction is the work done over the work expected,
// re-estimates never move it back, and the solvers report it from the transport balance's
// backward pass to the last gather, only forward, reaching 1 at the end, and stop wherever the
// callback asks them to.
#include "CoreTestHelpers.h"
#include "HierarchicalSolver.h"
#include "ProgressPlan.h"
#include "SceneLibrary.h"

#include <gtest/gtest.h>

#include <vector>

using namespace globalcube;

TEST(ProgressPlan, TheFractionIsTheWorkDoneOverTheWorkExpected)
{
  std::vector<double> reported;
  ProgressPlan plan(
    [&](double fraction)
    {
      reported.push_back(fraction);
      return true;
    });
  const ProgressPlan::Phase setup = plan.AddPhase(1.0, 2.0);
  const ProgressPlan::Phase sweeps = plan.AddPhase(4.0, 1.0);
  EXPECT_EQ(plan.GetFraction(), 0.0);
  EXPECT_TRUE(plan.ReportStep(setup, 0.0)(0.5));
  EXPECT_DOUBLE_EQ(plan.GetFraction(), 1.0 / 6.0);
  EXPECT_TRUE(plan.Report(sweeps, 2.0)); // phases may run in any order
  EXPECT_DOUBLE_EQ(plan.GetFraction(), 3.0 / 6.0);
  EXPECT_TRUE(plan.Report(sweeps, 1.0)); // progress never goes back
  EXPECT_DOUBLE_EQ(plan.GetFraction(), 3.0 / 6.0);
  EXPECT_TRUE(plan.Report(setup, 1.0));
  EXPECT_TRUE(plan.Report(sweeps, 9.0)); // no further than the phase's steps
  EXPECT_EQ(plan.GetFraction(), 1.0);
  ASSERT_EQ(reported.size(), 5u);
  EXPECT_EQ(reported.back(), 1.0);
}

TEST(ProgressPlan, ReestimatesSpreadWhatIsLeftOverTheWorkLeft)
{
  ProgressPlan plan(ProgressPlan::Callback{});
  const ProgressPlan::Phase setup = plan.AddPhase(1.0, 10.0);
  const ProgressPlan::Phase sweeps = plan.AddPhase(10.0, 1.0);
  plan.Report(setup, 1.0);
  plan.Report(sweeps, 5.0);
  EXPECT_DOUBLE_EQ(plan.GetFraction(), 0.75);
  // Twice the sweeps expected: the fraction stays, the rest goes over the 15 sweeps left.
  plan.SetSteps(sweeps, 20.0);
  EXPECT_DOUBLE_EQ(plan.GetFraction(), 0.75);
  plan.Report(sweeps, 8.0);
  EXPECT_DOUBLE_EQ(plan.GetFraction(), 0.75 + 0.25 * 3.0 / 15.0);
  // Dearer sweeps: again the fraction stays.
  const double before = plan.GetFraction();
  plan.SetStepCost(sweeps, 3.0);
  EXPECT_DOUBLE_EQ(plan.GetFraction(), before);
  plan.Report(sweeps, 14.0);
  EXPECT_DOUBLE_EQ(plan.GetFraction(), before + (1.0 - before) * 6.0 / 12.0);
  // Fewer steps than done: the phase has done them all.
  plan.SetSteps(sweeps, 10.0);
  EXPECT_EQ(plan.GetSteps(sweeps), 14.0);
  EXPECT_EQ(plan.GetFraction(), 1.0);
}

TEST(ProgressPlan, TheCallbackAbortsTheRun)
{
  int calls = 0;
  ProgressPlan plan(
    [&](double)
    {
      ++calls;
      return false;
    });
  const ProgressPlan::Phase phase = plan.AddPhase(2.0, 1.0);
  EXPECT_FALSE(plan.Report(phase, 0.5));
  EXPECT_FALSE(plan.ReportStep(phase, 1.0)(0.5));
  EXPECT_EQ(calls, 2);
}

TEST(ProgressPlan, ADeferredPhaseAbortsTheNextReportOfAnother)
{
  bool abort = false;
  ProgressPlan plan([&](double) { return !abort; });
  const ProgressPlan::Phase setup = plan.AddPhase(1.0, 1.0);
  const ProgressPlan::Phase sweeps = plan.AddPhase(2.0, 1.0);
  plan.DeferAborts(setup);
  EXPECT_TRUE(plan.Report(setup, 0.5));
  abort = true; // asked once, during the setup
  EXPECT_TRUE(plan.Report(setup, 0.75));
  abort = false;
  EXPECT_TRUE(plan.Report(setup, 1.0));
  EXPECT_FALSE(plan.Report(sweeps, 0.5));
  EXPECT_FALSE(plan.Report(sweeps, 1.0));
}

namespace
{
/// The fractions a solve reported, and whether it finished.
struct SolveProgress
{
  std::vector<double> Fractions;
  bool Finished = false;
};

/// A solve whose callback stops it at its report number @p abortAt (0: never).
SolveProgress RunSolver(const Medium& medium, const SolverSettings& settings, std::size_t abortAt)
{
  SolveProgress run;
  SolverResult result;
  run.Finished = HierarchicalSolver(medium, settings)
                   .Solve(result,
                     [&](double fraction)
                     {
                       run.Fractions.push_back(fraction);
                       return run.Fractions.size() != abortAt;
                     });
  if (!run.Finished)
  {
    EXPECT_TRUE(result.Faces.empty()) << "an aborted run leaves the result untouched";
  }
  return run;
}

void ExpectProgressFromStartToEnd(int levels)
{
  const Medium medium = ToMedium(SceneLibrary::Make("haze-block", 8));
  SolverSettings settings;
  settings.FrameBufferSize = 4;
  settings.HierarchyLevels = levels;
  const SolveProgress full = RunSolver(medium, settings, 0);
  ASSERT_TRUE(full.Finished);
  ASSERT_GE(full.Fractions.size(), 10u);
  for (std::size_t n = 1; n < full.Fractions.size(); ++n)
  {
    EXPECT_GE(full.Fractions[n], full.Fractions[n - 1]) << "report " << n;
  }
  EXPECT_LT(full.Fractions.front(), 0.5);
  EXPECT_LT(full.Fractions[full.Fractions.size() - 2], 1.0);
  EXPECT_EQ(full.Fractions.back(), 1.0);
  // Stopped at any report -- the first comes from the backward pass of the transport balance --
  // the run reports no more and returns false.
  for (std::size_t abortAt = 1; abortAt <= full.Fractions.size(); ++abortAt)
  {
    const SolveProgress aborted = RunSolver(medium, settings, abortAt);
    EXPECT_FALSE(aborted.Finished) << "stopped at report " << abortAt;
    EXPECT_EQ(aborted.Fractions.size(), abortAt);
  }
}
} // namespace

TEST(SolverProgress, FlatRunsReportFromTheBalanceToTheEndAndStopAtAnyReport)
{
  ExpectProgressFromStartToEnd(0);
}

TEST(SolverProgress, HierarchicalRunsReportFromTheBalanceToTheEndAndStopAtAnyReport)
{
  ExpectProgressFromStartToEnd(2);
}
