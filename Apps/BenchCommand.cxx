// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube bench ...`: measurements that are not tests. Each prints a table of what it measured
 * on this machine, in one run, so that ratios between rows are meaningful.
 */
#include "CommandLine.h"

#include "FlatSolver.h"
#include "Medium.h"
#include "SceneLibrary.h"

#include <vtkSMPTools.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace globalcube
{
namespace cli
{
namespace
{
std::vector<int> ParseSizes(const std::string& text)
{
  std::vector<int> sizes;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    try
    {
      const int size = std::stoi(item);
      if (size < 1 || size > 1024)
      {
        throw UsageError("");
      }
      sizes.push_back(size);
    }
    catch (const std::exception&)
    {
      throw UsageError(
        "--sizes needs a comma-separated list of sizes in [1, 1024], not '" + text + "'");
    }
  }
  return sizes;
}

int BenchFlat(const Options& options)
{
  const std::vector<int> sizes = ParseSizes(options.String("--sizes", "32,64"));
  SolverSettings settings;
  settings.FrameBufferSize = static_cast<int>(options.Integer("--framebuffer", 16));
  settings.MaximumIterations = static_cast<int>(options.Integer("--steps", 2));
  settings.NumberOfThreads = static_cast<int>(options.Integer("--threads", 0));
  settings.ConvergenceTolerance = 1e-30; // run exactly --steps sweeps
  if (settings.FrameBufferSize < 1 || settings.MaximumIterations < 1 ||
    settings.NumberOfThreads < 0)
  {
    throw UsageError("--framebuffer and --steps must be >= 1, --threads >= 0");
  }
  int threads = settings.NumberOfThreads;
  vtkSMPTools::LocalScope(vtkSMPTools::Config(threads, "STDThread", false),
    [&threads]() { threads = vtkSMPTools::GetEstimatedNumberOfThreads(); });
  std::printf("bench flat: haze-block, R = %d, %d relaxation step(s) per size, CPU backend, "
              "%d thread(s)\n",
    settings.FrameBufferSize, settings.MaximumIterations, threads);
  std::printf("%6s %10s %12s %14s %12s %14s %14s %12s\n", "size", "voxels", "rays/step", "s/step",
    "rays/s", "voxel steps/s", "steps/ray", "peak MiB");
  for (int size : sizes)
  {
    const Medium medium = ToMedium(SceneLibrary::Make("haze-block", size));
    const FlatSolver solver(medium, settings);
    SolverResult result;
    solver.Solve(result);
    double seconds = 0.0;
    double rays = 0.0;
    double voxelSteps = 0.0;
    for (const RelaxationStep& step : result.Steps)
    {
      seconds += step.Seconds;
      rays += static_cast<double>(step.Rays);
      voxelSteps += step.VoxelSteps;
    }
    const double count = static_cast<double>(result.Steps.size());
    std::printf("%6d %10zu %12.4g %14.3f %12.4g %14.4g %14.1f %12.1f\n", size,
      medium.GetNumberOfVoxels(), rays / count, seconds / count, rays / seconds,
      voxelSteps / seconds, voxelSteps / rays, PeakMemoryMiB());
    std::fflush(stdout);
  }
  return 0;
}
} // namespace

int Bench(const std::vector<std::string>& args)
{
  if (args.empty())
  {
    throw UsageError("expected a benchmark name: flat");
  }
  const Options options(std::vector<std::string>(args.begin() + 1, args.end()),
    { { "--sizes", true }, { "--framebuffer", true }, { "--steps", true }, { "--threads", true } });
  if (args[0] == "flat")
  {
    return BenchFlat(options);
  }
  throw UsageError("unknown benchmark '" + args[0] + "' (known: flat)");
}

} // namespace cli
} // namespace globalcube
