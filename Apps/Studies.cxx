// SPDX-License-Identifier: BSD-3-Clause
#include "Studies.h"

#include "CommandLine.h"
#include "Plot.h"

#include "HierarchicalSolver.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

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

SolverResult TimedSolve(const Medium& medium, const SolverSettings& settings, double& seconds)
{
  const auto start = std::chrono::steady_clock::now();
  SolverResult result;
  HierarchicalSolver(medium, settings).Solve(result);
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

void WriteStudy(const Options& options, const std::string& name, const std::string& csv,
  const Plot& plot)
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
    { "--thresholds", true }, { "--sizes", true }, { "--reference", true },
    { "--tolerance", true }, { "--threads", true }, { "--final-gathers", true }, { "--csv", true },
    { "--plot", true }, { "--albedos", true }, { "--max-iterations", true }, { "--methods", true } };
  return options;
}

} // namespace cli
} // namespace globalcube
