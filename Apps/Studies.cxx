// SPDX-License-Identifier: BSD-3-Clause
#include "Studies.h"

#include "CommandLine.h"
#include "Plot.h"

#include "HierarchicalSolver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <sys/resource.h>

namespace globalcube
{
namespace cli
{

std::vector<double> ParseNumbers(const Options& options, const char* name, const char* fallback)
{
  std::vector<double> numbers;
  std::stringstream stream(options.String(name, fallback));
  std::string item;
  while (std::getline(stream, item, ','))
  {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(value >= 0.0) || !std::isfinite(value))
    {
      throw UsageError(std::string(name) + " needs a comma-separated list of numbers >= 0, not '" +
        options.String(name) + "'");
    }
    numbers.push_back(value);
  }
  if (numbers.empty())
  {
    throw UsageError(std::string(name) + " needs at least one value");
  }
  return numbers;
}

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

std::vector<std::pair<std::string, SolverSettings::AccelerationType>> ParseAccelerations(
  const Options& options, const char* fallback)
{
  std::vector<std::pair<std::string, Acceleration>> methods;
  std::istringstream list(options.String("--methods", fallback));
  for (std::string method; std::getline(list, method, ',');)
  {
    Acceleration acceleration = Acceleration::Auto;
    if (!ParseChoice(method, acceleration))
    {
      throw UsageError(
        "--methods takes " + ListChoiceTokens<Acceleration>() + ", not '" + method + "'");
    }
    methods.emplace_back(GetChoiceToken(acceleration), acceleration);
  }
  if (methods.empty())
  {
    throw UsageError("--methods needs at least one method");
  }
  return methods;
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

void WriteStudy(
  const Options& options, const std::string& name, const std::string& csv, const Plot& plot)
{
  const std::string csvPath = options.String("--csv", name + ".csv");
  const std::string plotPath = options.String("--plot", name + ".png");
  WriteText(csvPath, csv);
  plot.Write(plotPath);
  std::printf("wrote %s and %s\n", csvPath.c_str(), plotPath.c_str());
}

const std::map<std::string, bool>& StudyOptions()
{
  static const std::map<std::string, bool> options = { { "--scene", true }, { "--size", true },
    { "--framebuffer", true }, { "--levels", true }, { "--threshold", true },
    { "--thresholds", true }, { "--sizes", true }, { "--reference", true }, { "--tolerance", true },
    { "--threads", true }, { "--final-gathers", true }, { "--csv", true }, { "--plot", true },
    { "--albedos", true }, { "--max-iterations", true }, { "--methods", true },
    { "--scenes", true }, { "--groups", true }, { "--framebuffers", true },
    { "--tolerances", true }, { "--levels-list", true }, { "--device", true },
    { "--monte-carlo", true } };
  return options;
}

} // namespace cli
} // namespace globalcube
