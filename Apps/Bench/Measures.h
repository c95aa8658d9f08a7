// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Measures.h
 * What the studies measure: a timed solve, the paper's error (eq. 35) and the largest relative
 * error against a reference, and the cost of a run in CPU time and peak memory.
 */
#ifndef globalcube_bench_Measures_h
#define globalcube_bench_Measures_h

#include "FlatSolver.h"
#include "Medium.h"

#include <vector>

namespace globalcube
{
namespace bench
{

/// One solve (hierarchical or flat, HierarchicalSolver) on the CPU backend or @p backend, timed.
SolverResult TimedSolve(const Medium& medium, const SolverSettings& settings, double& seconds,
  const SweepOperatorFactory& backend = SweepOperatorFactory());
/// The paper's eq. 35 error, the 2-norm of the difference relative to the reference's.
double RelativeError(const std::vector<float>& values, const std::vector<float>& reference);
/**
 * The largest |value - reference| / reference over the entries (voxels and channels) whose
 * reference is at least @p floor times the reference's largest entry.
 */
double MaximumRelativeError(
  const std::vector<float>& values, const std::vector<float>& reference, double floor);
/// The threads vtkSMPTools runs for @p requested (0: all the machine's).
int CpuThreads(int requested);
/// Peak resident memory of this process since its start, in MiB.
double PeakMemoryMiB();
/// Start a new peak of this process's resident memory: the freed heap back to the system (glibc)
/// and the peak reset to the resident memory now (Linux: /proc/self/clear_refs); false where the
/// kernel does not allow it, and the peak stays the process's.
bool ResetPeakMemory();
/// The process's peak resident memory (VmHWM) since ResetPeakMemory, in MiB; without /proc, the
/// peak since the start (PeakMemoryMiB).
double PeakMemorySinceResetMiB();
/// The CPU seconds (user and system, all threads) this process has used: a cost that other jobs
/// on the machine do not inflate, unlike the wall time.
double ProcessCpuSeconds();

} // namespace bench
} // namespace globalcube

#endif
