// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube-bench mpi`: strong scaling of the divided run. For each of --runs
 * (SCENE:SIZE:LEVELS) and each of --configurations (RANKSxTHREADS), it starts
 * `mpirun -np RANKS globalcube-bench mpi-worker ...` (this executable, under vtkMPIController)
 * and reads back what the worker's first rank measured: the whole solve's seconds, its sweeps'
 * (the relaxation steps and final gathers of the convergence table) and the rest (the tables,
 * the transport balance's backward pass, the direct pass: the setup), the exchange's seconds
 * and the bytes a rank receives per sweep, the load imbalance (the slowest rank's gather over the
 * mean), the largest peak memory of a rank, and the speedup over the run's first configuration.
 * The runs are the CPU backend's.
 */
#include "Studies.h"

#include "Measures.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"

#include "HierarchicalSolver.h"
#include "vtkGlobalCubeControllerDistribution.h"

#include <vtkMPIController.h>
#include <vtkNew.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

namespace globalcube
{
namespace bench
{
namespace
{
/// A run of --runs: a scene of the library at a size, with its hierarchy levels.
struct RunSpec
{
  std::string Text;
  std::string Scene;
  int Size = 0;
  int Levels = 0;
};

/// SCENE:SIZE:LEVELS; anything else throws UsageError.
RunSpec ParseRunSpec(const std::string& text)
{
  RunSpec spec{ text, {}, 0, 0 };
  std::istringstream fields(text);
  std::string size;
  std::string levels;
  std::getline(fields, spec.Scene, ':');
  std::getline(fields, size, ':');
  std::getline(fields, levels, ':');
  std::string rest;
  const bool parsed = !spec.Scene.empty() && cli::IsNumber<int>(size) && cli::IsNumber<int>(levels) &&
    !std::getline(fields, rest);
  spec.Size = parsed ? std::atoi(size.c_str()) : 0;
  spec.Levels = parsed ? std::atoi(levels.c_str()) : -1;
  if (!parsed || spec.Size < 2 || spec.Size > limits::MaximumSceneSize || spec.Levels < 0)
  {
    throw cli::UsageError("--runs: '" + text +
      "' must be SCENE:SIZE:LEVELS (a size of at least 2, levels of at least 0)");
  }
  MakeScene(spec.Scene, 2); // an unknown scene throws here
  return spec;
}

/// A configuration of --configurations: RANKSxTHREADS.
struct Configuration
{
  int Ranks = 1;
  int Threads = 1;
};

Configuration ParseConfiguration(const std::string& text)
{
  const std::size_t times = text.find('x');
  Configuration configuration;
  const bool parsed = times != std::string::npos && cli::IsNumber<int>(text.substr(0, times)) &&
    cli::IsNumber<int>(text.substr(times + 1));
  if (parsed)
  {
    configuration.Ranks = std::atoi(text.substr(0, times).c_str());
    configuration.Threads = std::atoi(text.substr(times + 1).c_str());
  }
  if (!parsed || configuration.Ranks < 1 || configuration.Threads < 1 ||
    configuration.Threads > cli::MaximumThreads)
  {
    throw cli::UsageError(
      "--configurations: '" + text + "' must be RANKSxTHREADS, each at least 1");
  }
  return configuration;
}

/// What the worker's first rank measures, written as "name value" lines.
struct WorkerMeasures
{
  double Seconds = 0.0;      ///< the whole solve
  double SweepSeconds = 0.0; ///< its relaxation steps and final gathers
  double Sweeps = 0.0;
  double Processes = 1.0;
  double ExchangeSeconds = 0.0; ///< the first rank's, over every sweep
  double ExchangedBytes = 0.0;  ///< received by the first rank, over every sweep
  double LoadImbalance = 1.0;   ///< over the sweeps, weighted by their seconds
  double PeakMemoryMiB = 0.0;   ///< the largest of the ranks'
  double Converged = 0.0; ///< 1 where the run converged

  std::map<std::string, double*> Fields()
  {
    return { { "seconds", &this->Seconds }, { "sweep_seconds", &this->SweepSeconds },
      { "exchange_seconds", &this->ExchangeSeconds },
      { "exchanged_bytes", &this->ExchangedBytes }, { "load_imbalance", &this->LoadImbalance },
      { "peak_memory_mib", &this->PeakMemoryMiB }, { "sweeps", &this->Sweeps },
      { "processes", &this->Processes }, { "converged", &this->Converged } };
  }
};

struct MpiOptions
{
  std::vector<std::string> Runs = { "lounge:48:2", "haze-block:64:0" };
  std::vector<std::string> Configurations = { "1x1", "2x1", "1x2" };
  int FrameBufferSize = 8;
  std::string MpiRun = "mpirun";
  ReportFiles Report;
};

struct MpiSetting
{
  RunSpec Run;
  Configuration Processes;
  bool First = false; ///< the run's first configuration, which the speedups are against
};

struct MpiRow
{
  MpiSetting Setting;
  WorkerMeasures Measured;
  double Speedup = 1.0;
};

class MpiStudy : public Study<MpiOptions, MpiSetting, MpiRow>
{
public:
  using Study::Study;

  std::vector<MpiSetting> Plan() override
  {
    std::vector<MpiSetting> plan;
    for (const std::string& run : this->Options.Runs)
    {
      const RunSpec spec = ParseRunSpec(run);
      for (const std::string& text : this->Options.Configurations)
      {
        plan.push_back({ spec, ParseConfiguration(text), plan.empty() || plan.back().Run.Text != run });
      }
    }
    return plan;
  }

  std::string Describe() const override
  {
    std::ostringstream text;
    text << "bench mpi: R = " << this->Options.FrameBufferSize
         << ", CPU backend, each configuration RANKSxTHREADS under " << this->Options.MpiRun
         << " (--oversubscribe; --bind-to none with more than one thread)";
    return text.str();
  }

  void Measure(const MpiSetting& setting, std::vector<MpiRow>& rows) override
  {
    const std::filesystem::path out = std::filesystem::temp_directory_path() /
      ("globalcube-bench-mpi-" + std::to_string(::getpid()) + ".txt");
    std::filesystem::remove(out);
    std::ostringstream command;
    // Open MPI binds each rank of a small job to one core: a rank's threads need them unbound.
    const char* binding = setting.Processes.Threads > 1 ? " --bind-to none" : "";
    command << this->Options.MpiRun << " -np " << setting.Processes.Ranks << " --oversubscribe"
            << binding << " '"
            << std::filesystem::read_symlink("/proc/self/exe").string() << "' mpi-worker --scene "
            << setting.Run.Scene << " --size " << setting.Run.Size << " --levels "
            << setting.Run.Levels << " --framebuffer " << this->Options.FrameBufferSize
            << " --threads " << setting.Processes.Threads << " --out '" << out.string() << "'";
    if (::geteuid() == 0)
    {
      // Open MPI refuses root without both.
      ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
      ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    }
    if (std::system(command.str().c_str()) != 0 || !std::filesystem::exists(out))
    {
      throw std::runtime_error("bench mpi: the worker failed: " + command.str());
    }
    MpiRow row;
    row.Setting = setting;
    std::map<std::string, double*> fields = row.Measured.Fields();
    std::ifstream file(out);
    std::string name;
    for (double value = 0.0; file >> name >> value;)
    {
      if (fields.count(name))
      {
        *fields[name] = value;
      }
    }
    std::filesystem::remove(out);
    if (row.Measured.Processes != setting.Processes.Ranks || row.Measured.Sweeps < 1)
    {
      throw std::runtime_error("bench mpi: the worker's report is incomplete: " + command.str());
    }
    const auto first = std::find_if(rows.rbegin(), rows.rend(),
      [](const MpiRow& earlier) { return earlier.Setting.First; });
    row.Speedup = setting.First ? 1.0 : first->Measured.Seconds / row.Measured.Seconds;
    rows.push_back(row);
  }

  std::vector<Column<MpiRow>> Columns() const override
  {
    using Row = MpiRow;
    const auto perSweep = [](const Row& row, double total)
    { return vtkVariant(total / row.Measured.Sweeps); };
    return {
      { "scene", [](const Row& row) { return vtkVariant(row.Setting.Run.Scene); } },
      { "size", [](const Row& row) { return vtkVariant(row.Setting.Run.Size); } },
      { "levels", [](const Row& row) { return vtkVariant(row.Setting.Run.Levels); } },
      { "ranks", [](const Row& row) { return vtkVariant(row.Setting.Processes.Ranks); } },
      { "threads", [](const Row& row) { return vtkVariant(row.Setting.Processes.Threads); } },
      { "seconds", [](const Row& row) { return vtkVariant(row.Measured.Seconds); } },
      { "setup_seconds",
        [](const Row& row)
        { return vtkVariant(row.Measured.Seconds - row.Measured.SweepSeconds); } },
      { "sweeps",
        [](const Row& row) { return vtkVariant(static_cast<int>(row.Measured.Sweeps)); } },
      { "seconds_per_sweep",
        [perSweep](const Row& row) { return perSweep(row, row.Measured.SweepSeconds); } },
      { "exchange_seconds_per_sweep",
        [perSweep](const Row& row) { return perSweep(row, row.Measured.ExchangeSeconds); } },
      { "exchange_share_of_sweep",
        [](const Row& row)
        { return vtkVariant(row.Measured.ExchangeSeconds / row.Measured.SweepSeconds); } },
      { "bytes_received_per_sweep",
        [perSweep](const Row& row) { return perSweep(row, row.Measured.ExchangedBytes); } },
      { "load_imbalance", [](const Row& row) { return vtkVariant(row.Measured.LoadImbalance); } },
      { "peak_memory_mib_per_rank",
        [](const Row& row) { return vtkVariant(row.Measured.PeakMemoryMiB); } },
      { "converged",
        [](const Row& row) { return vtkVariant(static_cast<int>(row.Measured.Converged)); } },
      { "speedup", [](const Row& row) { return vtkVariant(row.Speedup); } },
    };
  }

  Plot Draw(const std::vector<MpiRow>& rows) const override
  {
    Plot plot("Speedup of the whole solve over 1 rank x 1 thread", "cores (ranks x threads)",
      "speedup", Plot::Axes::Linear);
    for (const std::string& run : this->Options.Runs)
    {
      for (const bool ranks : { true, false })
      {
        PlotSeries series{ run + (ranks ? ", ranks" : ", threads"), {}, {}, false };
        for (const MpiRow& row : rows)
        {
          const Configuration& c = row.Setting.Processes;
          if (row.Setting.Run.Text == run && (ranks ? c.Threads == 1 : c.Ranks == 1))
          {
            series.X.push_back(c.Ranks * c.Threads);
            series.Y.push_back(row.Speedup);
          }
        }
        if (series.X.size() > 1)
        {
          plot.Series.push_back(series);
        }
      }
    }
    return plot;
  }
};

struct WorkerOptions
{
  SceneChoice Scene;
  int Levels = 0;
  int FrameBufferSize = 8;
  int Threads = 1;
  std::string Out;
};

/// One configuration, in every rank of an MPI job: the solve divided among the ranks.
void RunWorker(const WorkerOptions& options)
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(nullptr, nullptr);
  vtkMultiProcessController::SetGlobalController(controller);
  WorkerMeasures measures;
  {
    const Medium medium = MakeScene(options.Scene.Name, options.Scene.Size);
    const vtkGlobalCubeControllerDistribution processes(controller);
    SolverSettings settings;
    settings.FrameBufferSize = options.FrameBufferSize;
    settings.HierarchyLevels = options.Levels;
    settings.NumberOfThreads = options.Threads;
    settings.Processes = controller->GetNumberOfProcesses() > 1 ? &processes : nullptr;
    controller->Barrier(); // every rank starts together
    const SolverResult result = TimedSolve(medium, settings, measures.Seconds);
    double weightedImbalance = 0.0;
    for (const RelaxationStep& step : result.Steps)
    {
      measures.SweepSeconds += step.Seconds;
      measures.ExchangeSeconds += step.ExchangeSeconds;
      measures.ExchangedBytes += step.ExchangedBytes;
      weightedImbalance += step.Seconds * step.LoadImbalance;
    }
    measures.Sweeps = static_cast<double>(result.Steps.size());
    measures.LoadImbalance =
      measures.SweepSeconds > 0.0 ? weightedImbalance / measures.SweepSeconds : 1.0;
    measures.Processes = controller->GetNumberOfProcesses();
    measures.Converged = result.Converged ? 1.0 : 0.0;
    std::vector<double> peak = { PeakMemoryMiB() };
    processes.AllReduceMaximum(peak);
    measures.PeakMemoryMiB = peak[0];
  }
  if (controller->GetLocalProcessId() == 0)
  {
    std::ofstream file(options.Out);
    for (const auto& field : measures.Fields())
    {
      file << field.first << ' ' << *field.second << '\n';
    }
  }
  controller->Finalize();
}
} // namespace

void AddMpiStudy(CLI::App& program)
{
  auto options = std::make_shared<MpiOptions>();
  CLI::App* command = AddStudy<MpiStudy>(program, "mpi",
    "Strong scaling of the run divided among MPI ranks: seconds, setup, sweeps, exchange, load "
    "imbalance and memory per rank for each RANKSxTHREADS.",
    options, options->Report);
  cli::AddOption(*command, "--runs", options->Runs,
    "the runs, SCENE:SIZE:LEVELS (globalcube scenes lists the scenes)");
  cli::AddOption(*command, "--configurations", options->Configurations,
    "RANKSxTHREADS each; the speedups are over a run's first");
  AddFrameBufferOption(*command, "--framebuffer", options->FrameBufferSize, "R");
  cli::AddOption(*command, "--mpirun", options->MpiRun, "Open MPI's launcher");

  auto worker = std::make_shared<WorkerOptions>();
  CLI::App* run = cli::AddCommand(program, "mpi-worker",
    "One configuration of bench mpi, run by every rank of an MPI job.",
    [worker]() { RunWorker(*worker); });
  run->group(""); // started by bench mpi, not by users
  AddSceneOptions(*run, worker->Scene);
  cli::AddOption(*run, "--levels", worker->Levels, "hierarchy levels")->check(cli::AtLeast(0));
  AddFrameBufferOption(*run, "--framebuffer", worker->FrameBufferSize, "R");
  AddThreadsOption(*run, worker->Threads);
  cli::AddOption(*run, "--out", worker->Out, "where the first rank writes its measures")
    ->required();
}

} // namespace bench
} // namespace globalcube
