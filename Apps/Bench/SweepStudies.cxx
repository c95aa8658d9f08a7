// SPDX-License-Identifier: BSD-3-Clause
/**
 * The rate of the flat sweep on haze-block at several grid sizes, each a few relaxation steps at
 * a fixed R:
 * - `bench flat`: the CPU backend's seconds, rays and voxel steps per step, and the backward
 *   gather that makes the sweeps conservative (TransportBalance.h);
 * - `bench backends`: the CPU and the OpenGL backend in the same run, against the raw ray-march
 *   limit of the OpenGL context (RayMarchLimit.h).
 */
#include "Studies.h"

#include "Measures.h"
#include "RayMarchLimit.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"

#include "CellModel.h"
#include "CubeTables.h"
#include "TransportBalance.h"
#include "vtkGlobalCubeSweepBackend.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <sstream>

namespace globalcube
{
namespace bench
{
namespace
{
/// The options of both studies.
struct SweepOptions
{
  std::vector<int> Sizes = { 32, 64 };
  int FrameBufferSize = defaults::FrameBufferSize;
  int Steps = 2;
  int Threads = 0;
  ReportFiles Report;
};

void AddSweepOptions(CLI::App& command, SweepOptions& options)
{
  AddGridSizesOption(command, options.Sizes);
  AddFrameBufferOption(command, "--framebuffer", options.FrameBufferSize, "R");
  cli::AddOption(command, "--steps", options.Steps, "relaxation steps per size and backend")
    ->check(cli::AtLeast(1));
  AddThreadsOption(command, options.Threads);
}

/// Settings that run exactly @p options.Steps Jacobi sweeps.
SolverSettings SweepSettings(const SweepOptions& options)
{
  SolverSettings settings;
  settings.FrameBufferSize = options.FrameBufferSize;
  settings.MaximumIterations = options.Steps;
  settings.NumberOfThreads = options.Threads;
  settings.ConvergenceTolerance = 1e-30;
  settings.Acceleration = SolverSettings::AccelerationType::Jacobi;
  return settings;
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

/// A plot of seconds per relaxation step against the grid size, log-log.
Plot SecondsPerStepPlot(const std::string& title)
{
  return Plot(title, "voxels along each axis", "seconds per relaxation step", Plot::Axes::LogLog);
}

struct FlatRow
{
  int Size = 0;
  std::size_t Voxels = 0;
  SweepRate Rate;
  double BalanceSeconds = 0.0;
  double PeakMiB = 0.0;
};

class FlatStudy : public Study<SweepOptions, int, FlatRow>
{
public:
  explicit FlatStudy(const SweepOptions& options)
    : Study(options)
    , Settings(SweepSettings(options))
  {
  }

  std::vector<int> Plan() override { return this->Options.Sizes; }

  std::string Describe() const override
  {
    std::ostringstream text;
    text << "bench flat: haze-block, R = " << this->Settings.FrameBufferSize << ", "
         << this->Settings.MaximumIterations << " relaxation step(s) per size, CPU backend, "
         << CpuThreads(this->Settings.NumberOfThreads) << " thread(s)";
    return text.str();
  }

  void Measure(const int& size, std::vector<FlatRow>& rows) override
  {
    const Medium medium = MakeScene("haze-block", size);
    FlatRow row;
    row.Size = size;
    row.Voxels = medium.GetNumberOfVoxels();
    row.Rate = MeasureSweeps(medium, this->Settings);
    row.BalanceSeconds = MeasureTransportBalance(medium, this->Settings);
    row.PeakMiB = PeakMemoryMiB();
    rows.push_back(row);
  }

  std::vector<Column<FlatRow>> Columns() const override
  {
    return {
      { "size", [](const FlatRow& row) { return vtkVariant(row.Size); } },
      { "voxels", [](const FlatRow& row) { return vtkVariant(row.Voxels); } },
      { "rays_per_step", [](const FlatRow& row) { return vtkVariant(row.Rate.Rays); } },
      { "seconds_per_step", [](const FlatRow& row) { return vtkVariant(row.Rate.Seconds); } },
      { "rays_per_second",
        [](const FlatRow& row) { return vtkVariant(row.Rate.Rays / row.Rate.Seconds); } },
      { "voxel_steps_per_second",
        [](const FlatRow& row) { return vtkVariant(row.Rate.VoxelSteps / row.Rate.Seconds); } },
      { "voxel_steps_per_ray",
        [](const FlatRow& row) { return vtkVariant(row.Rate.VoxelSteps / row.Rate.Rays); } },
      { "balance_seconds", [](const FlatRow& row) { return vtkVariant(row.BalanceSeconds); } },
      { "peak_mib", [](const FlatRow& row) { return vtkVariant(row.PeakMiB); } },
    };
  }

  Plot Draw(const std::vector<FlatRow>& rows) const override
  {
    Plot plot = SecondsPerStepPlot("The flat sweep on the CPU backend");
    plot.Series = { { "relaxation step", {}, {} }, { "transport balance (once)", {}, {} } };
    for (const FlatRow& row : rows)
    {
      plot.Series[0].X.push_back(row.Size);
      plot.Series[0].Y.push_back(row.Rate.Seconds);
      plot.Series[1].X.push_back(row.Size);
      plot.Series[1].Y.push_back(row.BalanceSeconds);
    }
    return plot;
  }

private:
  SolverSettings Settings;
};

struct BackendRow
{
  int Size = 0;
  std::string Backend;
  std::string Device;
  SweepRate Rate;
  double RawLimit = 0.0;   ///< voxel steps per second of the context's raw ray march
  double CpuSeconds = 0.0; ///< the CPU backend's seconds per step at this size
  double PeakMiB = 0.0;
};

struct BackendsOptions
{
  SweepOptions Sweeps;
  Device TheDevice = Device::Auto;
};

class BackendsStudy : public Study<BackendsOptions, int, BackendRow>
{
public:
  explicit BackendsStudy(const BackendsOptions& options)
    : Study(options)
    , Settings(SweepSettings(options.Sweeps))
  {
  }

  std::vector<int> Plan() override
  {
    this->Backend.TakeReference(vtkGlobalCubeSweepBackend::New());
    if (!this->Backend)
    {
      throw std::runtime_error("no accelerated sweep backend is registered");
    }
    this->Backend->SetDevice(static_cast<int>(this->Options.TheDevice));
    const int largest =
      *std::max_element(this->Options.Sweeps.Sizes.begin(), this->Options.Sweeps.Sizes.end());
    const std::string unsupported =
      this->Backend->CheckSupport({ largest, largest, largest }, 1, this->Settings.FrameBufferSize);
    if (!unsupported.empty())
    {
      throw std::runtime_error(unsupported);
    }
    this->RawLimit = MeasureRayMarchLimit(static_cast<int>(this->Options.TheDevice), 64, 256);
    return this->Options.Sweeps.Sizes;
  }

  std::string Describe() const override
  {
    std::ostringstream text;
    text << "bench backends: haze-block, R = " << this->Settings.FrameBufferSize << ", "
         << this->Settings.MaximumIterations << " relaxation step(s) per size and backend\n"
         << "CPU: " << CpuThreads(this->Settings.NumberOfThreads)
         << " thread(s); OpenGL: " << this->Backend->GetDeviceDescription() << "\n"
         << "raw ray-march limit of the context (64^3 float texture, 256 steps per fragment): "
         << this->RawLimit << " voxel steps/s";
    return text.str();
  }

  void Measure(const int& size, std::vector<BackendRow>& rows) override
  {
    const Medium medium = MakeScene("haze-block", size);
    BackendRow cpu;
    cpu.Size = size;
    cpu.Backend = "cpu";
    cpu.Device = std::to_string(CpuThreads(this->Settings.NumberOfThreads)) + " threads";
    cpu.Rate = MeasureSweeps(medium, this->Settings);
    cpu.RawLimit = this->RawLimit;
    cpu.CpuSeconds = cpu.Rate.Seconds;
    cpu.PeakMiB = PeakMemoryMiB();
    BackendRow gpu = cpu;
    gpu.Backend = "opengl";
    gpu.Device = this->Backend->GetDeviceDescription();
    gpu.Rate = MeasureSweeps(medium, this->Settings, this->Backend->GetSweepFactory());
    gpu.PeakMiB = PeakMemoryMiB();
    rows.push_back(cpu);
    rows.push_back(gpu);
  }

  std::vector<Column<BackendRow>> Columns() const override
  {
    return {
      { "size", [](const BackendRow& row) { return vtkVariant(row.Size); } },
      { "backend", [](const BackendRow& row) { return vtkVariant(row.Backend); } },
      { "rays_per_step", [](const BackendRow& row) { return vtkVariant(row.Rate.Rays); } },
      { "seconds_per_step", [](const BackendRow& row) { return vtkVariant(row.Rate.Seconds); } },
      { "voxel_steps_per_second",
        [](const BackendRow& row) { return vtkVariant(row.Rate.VoxelSteps / row.Rate.Seconds); } },
      { "raw_limit_voxel_steps_per_second",
        [](const BackendRow& row) { return vtkVariant(row.RawLimit); } },
      { "fraction_of_raw_limit",
        [](const BackendRow& row)
        { return vtkVariant(row.Rate.VoxelSteps / row.Rate.Seconds / row.RawLimit); } },
      { "speedup_over_cpu",
        [](const BackendRow& row) { return vtkVariant(row.CpuSeconds / row.Rate.Seconds); } },
      { "peak_mib", [](const BackendRow& row) { return vtkVariant(row.PeakMiB); } },
      { "device", [](const BackendRow& row) { return vtkVariant(row.Device); } },
    };
  }

  Plot Draw(const std::vector<BackendRow>& rows) const override
  {
    Plot plot = SecondsPerStepPlot("The flat sweep on the CPU and the OpenGL backend");
    plot.Series = { { "cpu", {}, {} }, { "opengl", {}, {} } };
    for (const BackendRow& row : rows)
    {
      PlotSeries& series = plot.Series[row.Backend == "cpu" ? 0 : 1];
      series.X.push_back(row.Size);
      series.Y.push_back(row.Rate.Seconds);
    }
    return plot;
  }

private:
  SolverSettings Settings;
  vtkSmartPointer<vtkGlobalCubeSweepBackend> Backend;
  double RawLimit = 0.0;
};
} // namespace

void AddSweepStudies(CLI::App& program)
{
  auto flat = std::make_shared<SweepOptions>();
  CLI::App* flatCommand = AddStudy<FlatStudy>(program, "flat",
    "The flat sweep on the CPU backend: seconds, rays and voxel steps per relaxation step, and "
    "the transport balance, on haze-block.",
    flat, flat->Report);
  AddSweepOptions(*flatCommand, *flat);

  auto backends = std::make_shared<BackendsOptions>();
  CLI::App* command = AddStudy<BackendsStudy>(program, "backends",
    "The flat sweep on the CPU and the OpenGL backend, and the OpenGL context's raw ray-march "
    "limit, on haze-block.",
    backends, backends->Sweeps.Report);
  AddSweepOptions(*command, backends->Sweeps);
  cli::AddChoiceOption(*command, "--device", backends->TheDevice, "the OpenGL device");
}

} // namespace bench
} // namespace globalcube
