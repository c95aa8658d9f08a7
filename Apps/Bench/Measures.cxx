// SPDX-License-Identifier: BSD-3-Clause
#include "Measures.h"

#include "HierarchicalSolver.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <sys/resource.h>

namespace globalcube
{
namespace bench
{

SolverResult TimedSolve(const Medium& medium, const SolverSettings& settings, double& seconds,
  const SweepOperatorFactory& backend)
{
  const auto start = std::chrono::steady_clock::now();
  SolverResult result;
  HierarchicalSolver(medium, settings).Solve(result, FlatSolver::ProgressCallback(), backend);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

double RelativeError(const std::vector<float>& values, const std::vector<float>& reference)
{
  double difference = 0.0;
  double norm = 0.0;
  for (std::size_t n = 0; n < reference.size(); ++n)
  {
    const double d = static_cast<double>(values[n]) - reference[n];
    difference += d * d;
    norm += static_cast<double>(reference[n]) * reference[n];
  }
  return norm > 0.0 ? std::sqrt(difference / norm) : 0.0;
}

double MaximumRelativeError(
  const std::vector<float>& values, const std::vector<float>& reference, double floor)
{
  const float largest =
    reference.empty() ? 0.0f : *std::max_element(reference.begin(), reference.end());
  const double smallest = floor * largest;
  double error = 0.0;
  for (std::size_t n = 0; n < reference.size(); ++n)
  {
    if (reference[n] > 0.0f && reference[n] >= smallest)
    {
      error =
        std::max(error, std::fabs(static_cast<double>(values[n]) - reference[n]) / reference[n]);
    }
  }
  return error;
}

int CpuThreads(int requested)
{
  int threads = requested;
  vtkSMPTools::LocalScope(vtkSMPTools::Config(threads, "STDThread", false),
    [&threads]() { threads = vtkSMPTools::GetEstimatedNumberOfThreads(); });
  return threads;
}

double PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

bool ResetPeakMemory()
{
#ifdef __GLIBC__
  // The heap that earlier runs freed goes back to the system, so that it is not counted again.
  malloc_trim(0);
#endif
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  return !clear.fail();
}

double PeakMemorySinceResetMiB()
{
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
  {
    if (line.compare(0, 6, "VmHWM:") == 0)
    {
      return std::strtod(line.c_str() + 6, nullptr) / 1024.0; // kB
    }
  }
  return PeakMemoryMiB();
}

double ProcessCpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
    1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

} // namespace bench
} // namespace globalcube
