// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Studies.h
 * The `globalcube bench` studies that solve whole scenes: the paper's studies of the hierarchy
 * (`table1`, `framebuffer`, `threshold`, HierarchyStudies.cxx) and the acceleration at high albedo
 * (`albedo`, AlbedoStudy.cxx), with the helpers they share.
 */
#ifndef globalcube_Studies_h
#define globalcube_Studies_h

#include "FlatSolver.h"
#include "Medium.h"

#include <map>
#include <string>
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

/// The comma-separated numbers >= 0 of option @p name (UsageError otherwise).
std::vector<double> ParseNumbers(const Options& options, const char* name, const char* fallback);
/// One solve (hierarchical or flat, HierarchicalSolver) on the CPU backend, timed.
SolverResult TimedSolve(const Medium& medium, const SolverSettings& settings, double& seconds);
/// Write a study's table to --csv and its plot to --plot (defaults NAME.csv, NAME.png).
void WriteStudy(const Options& options, const std::string& name, const std::string& csv,
  const Plot& plot);
/// The paper's eq. 35 error, the 2-norm of the difference relative to the reference's.
double RelativeError(const std::vector<float>& values, const std::vector<float>& reference);

} // namespace cli
} // namespace globalcube

#endif
