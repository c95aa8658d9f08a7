// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Studies.h
 * The `globalcube bench` studies that solve whole scenes: the paper's studies of the hierarchy
 * (`table1`, `framebuffer`, `threshold`, HierarchyStudies.cxx) and the acceleration at high albedo
 * (`albedo`, AlbedoStudy.cxx), every setting that trades accuracy for time against a reference
 * (`accuracy`, AccuracyStudy.cxx), with the helpers they share.
 */
#ifndef globalcube_Studies_h
#define globalcube_Studies_h

#include "FlatSolver.h"
#include "Medium.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace globalcube
{
namespace cli
{
class Options;
struct Plot;

/// The options the studies take (name -> takes a value).
const std::map<std::string, bool>& StudyOptions();
int BenchTable1(const Options& options);
int BenchFrameBuffer(const Options& options);
int BenchThreshold(const Options& options);
int BenchAlbedo(const Options& options);
int BenchAccuracy(const Options& options);
int BenchEffects(const Options& options);

/// The comma-separated numbers >= 0 of option @p name (UsageError otherwise).
std::vector<double> ParseNumbers(const Options& options, const char* name, const char* fallback);
/// One solve (hierarchical or flat, HierarchicalSolver) on the CPU backend or @p backend, timed.
SolverResult TimedSolve(const Medium& medium, const SolverSettings& settings, double& seconds,
  const SweepOperatorFactory& backend = SweepOperatorFactory());
/// Write a study's table to --csv and its plot to --plot (defaults NAME.csv, NAME.png).
void WriteStudy(
  const Options& options, const std::string& name, const std::string& csv, const Plot& plot);
/// The paper's eq. 35 error, the 2-norm of the difference relative to the reference's.
double RelativeError(const std::vector<float>& values, const std::vector<float>& reference);
/**
 * The largest |value - reference| / reference over the entries (voxels and channels) whose
 * reference is at least @p floor times the reference's largest entry.
 */
double MaximumRelativeError(
  const std::vector<float>& values, const std::vector<float>& reference, double floor);
/// The relaxation methods of --methods (tokens of globalcube::Acceleration), in its order.
std::vector<std::pair<std::string, SolverSettings::AccelerationType>> ParseAccelerations(
  const Options& options, const char* fallback);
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

} // namespace cli
} // namespace globalcube

#endif
