// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube bench ...`: measurements that are not tests. Each prints a table of what it measured
 * on this machine, in one run, so that ratios between rows are meaningful.
 */
#include "CommandLine.h"
#include "Studies.h"

#include "CellModel.h"
#include "CubeTables.h"
#include "FlatSolver.h"
#include "Medium.h"
#include "SceneLibrary.h"
#include "TransportBalance.h"
#include "vtkGlobalCubeOffscreenWindow.h"
#include "vtkGlobalCubeOpenGLSweepBackend.h"

#include <vtkNew.h>
#include <vtkSMPTools.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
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

/// Seconds, rays and voxel steps per relaxation step of one solve.
struct SweepRate
{
  double Seconds = 0.0;
  double Rays = 0.0;
  double VoxelSteps = 0.0;
};

SweepRate MeasureSweeps(const Medium& medium, const SolverSettings& settings,
  const SweepOperatorFactory& backend = SweepOperatorFactory())
{
  SolverResult result;
  FlatSolver(medium, settings).Solve(result, FlatSolver::ProgressCallback(), backend);
  SweepRate rate;
  for (const RelaxationStep& step : result.Steps)
  {
    rate.Seconds += step.Seconds;
    rate.Rays += static_cast<double>(step.Rays);
    rate.VoxelSteps += step.VoxelSteps;
  }
  const double count = static_cast<double>(result.Steps.size());
  rate.Seconds /= count;
  rate.Rays /= count;
  rate.VoxelSteps /= count;
  return rate;
}

/// Settings that run exactly --steps sweeps at --framebuffer with --threads.
SolverSettings BenchSettings(const Options& options)
{
  SolverSettings settings;
  settings.FrameBufferSize = static_cast<int>(options.Integer("--framebuffer", 16));
  settings.MaximumIterations = static_cast<int>(options.Integer("--steps", 2));
  settings.NumberOfThreads = static_cast<int>(options.Integer("--threads", 0));
  settings.ConvergenceTolerance = 1e-30;
  settings.Acceleration = SolverSettings::AccelerationType::Jacobi;
  if (settings.FrameBufferSize < 1 || settings.MaximumIterations < 1 ||
    settings.NumberOfThreads < 0)
  {
    throw UsageError("--framebuffer and --steps must be >= 1, --threads >= 0");
  }
  return settings;
}

int CpuThreads(int requested)
{
  int threads = requested;
  vtkSMPTools::LocalScope(vtkSMPTools::Config(threads, "STDThread", false),
    [&threads]() { threads = vtkSMPTools::GetEstimatedNumberOfThreads(); });
  return threads;
}

/**
 * `bench backends`: seconds per relaxation step and voxel steps per second of the CPU and the
 * OpenGL backend on haze-block, and the context's raw ray-march limit measured in the same run.
 */
int BenchBackends(const Options& options)
{
  const std::vector<int> sizes = ParseSizes(options.String("--sizes", "32,64"));
  const SolverSettings settings = BenchSettings(options);
  vtkNew<vtkGlobalCubeOpenGLSweepBackend> projector;
  projector->SetDevice(static_cast<int>(options.Choose("--device", Device::Auto)));
  const std::string unsupported =
    projector->CheckSupport({ 64, 64, 64 }, 1, settings.FrameBufferSize);
  if (!unsupported.empty())
  {
    throw std::runtime_error(unsupported);
  }
  const double raw = projector->MeasureRayMarchLimit(64, 256);
  std::printf("bench backends: haze-block, R = %d, %d relaxation step(s) per size and backend\n",
    settings.FrameBufferSize, settings.MaximumIterations);
  std::printf("CPU: %d thread(s); OpenGL: %s\n", CpuThreads(settings.NumberOfThreads),
    projector->GetDeviceDescription().c_str());
  std::printf("raw ray-march limit of the context (64^3 float texture, 256 steps per fragment): "
              "%.4g voxel steps/s\n",
    raw);
  std::printf("%6s %8s %12s %14s %14s %12s %12s %10s\n", "size", "backend", "rays/step", "s/step",
    "voxel steps/s", "of raw", "vs CPU", "peak MiB");
  for (int size : sizes)
  {
    const Medium medium = ToMedium(SceneLibrary::Make("haze-block", size));
    const SweepRate cpu = MeasureSweeps(medium, settings);
    const SweepRate gpu = MeasureSweeps(medium, settings,
      [&](const SweepContext& context) { return projector->CreateSweep(context); });
    for (const auto& row : { std::make_pair("cpu", cpu), std::make_pair("opengl", gpu) })
    {
      const double rate = row.second.VoxelSteps / row.second.Seconds;
      std::printf("%6d %8s %12.4g %14.3f %14.4g %11.1f%% %11.2fx %10.1f\n", size, row.first,
        row.second.Rays, row.second.Seconds, rate, 100.0 * rate / raw,
        cpu.Seconds / row.second.Seconds, PeakMemoryMiB());
    }
    std::fflush(stdout);
  }
  return 0;
}

/// Seconds of the backward gather that makes the sweeps conservative (TransportBalance.h).
double MeasureTransportBalance(const Medium& medium, const SolverSettings& settings)
{
  const CubeTables tables(settings.FrameBufferSize, medium.GetSpacing(), medium.GetExtent());
  const CellModel cell(tables);
  double seconds = 0.0;
  vtkSMPTools::LocalScope(vtkSMPTools::Config(settings.NumberOfThreads, "STDThread", false),
    [&]()
    {
      const auto start = std::chrono::steady_clock::now();
      const TransportBalance balance = BalanceTransport(medium, tables, cell);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
  return seconds;
}

int BenchFlat(const Options& options)
{
  const std::vector<int> sizes = ParseSizes(options.String("--sizes", "32,64"));
  const SolverSettings settings = BenchSettings(options);
  const int threads = CpuThreads(settings.NumberOfThreads);
  std::printf("bench flat: haze-block, R = %d, %d relaxation step(s) per size, CPU backend, "
              "%d thread(s)\n",
    settings.FrameBufferSize, settings.MaximumIterations, threads);
  std::printf("%6s %10s %12s %14s %12s %14s %14s %12s %12s\n", "size", "voxels", "rays/step",
    "s/step", "rays/s", "voxel steps/s", "steps/ray", "balance s", "peak MiB");
  for (int size : sizes)
  {
    const Medium medium = ToMedium(SceneLibrary::Make("haze-block", size));
    const SweepRate rate = MeasureSweeps(medium, settings);
    const double balance = MeasureTransportBalance(medium, settings);
    std::printf("%6d %10zu %12.4g %14.3f %12.4g %14.4g %14.1f %12.3f %12.1f\n", size,
      medium.GetNumberOfVoxels(), rate.Rays, rate.Seconds, rate.Rays / rate.Seconds,
      rate.VoxelSteps / rate.Seconds, rate.VoxelSteps / rate.Rays, balance, PeakMemoryMiB());
    std::fflush(stdout);
  }
  return 0;
}
} // namespace

int Bench(const std::vector<std::string>& args)
{
  const std::string known =
    "flat, backends, table1, framebuffer, threshold, albedo, accuracy, effects";
  if (args.empty())
  {
    throw UsageError("expected a benchmark name: " + known);
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  const std::map<std::string, int (*)(const Options&)> studies = { { "table1", &BenchTable1 },
    { "framebuffer", &BenchFrameBuffer }, { "threshold", &BenchThreshold },
    { "albedo", &BenchAlbedo }, { "accuracy", &BenchAccuracy }, { "effects", &BenchEffects } };
  const auto study = studies.find(args[0]);
  if (study != studies.end())
  {
    return study->second(Options(rest, StudyOptions()));
  }
  const Options options(rest,
    { { "--sizes", true }, { "--framebuffer", true }, { "--steps", true }, { "--threads", true },
      { "--device", true } });
  if (args[0] == "flat")
  {
    return BenchFlat(options);
  }
  if (args[0] == "backends")
  {
    return BenchBackends(options);
  }
  throw UsageError("unknown benchmark '" + args[0] + "' (known: " + known + ")");
}

} // namespace cli
} // namespace globalcube
