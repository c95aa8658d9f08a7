// SPDX-License-Identifier: BSD-3-Clause
/**
 * The globalcube command: procedural scenes, the global cube solve, the Monte Carlo reference and
 * the benchmarks. Every error prints one line and exits with status 1; no output file is left
 * behind by a failed run.
 */
#include "CommandLine.h"
#include "Plot.h"

#include "vtkGlobalCubeMonteCarlo.h"
#include "vtkGlobalCubeRadiosity.h"
#include "vtkGlobalCubeScene.h"

#include "AccuracyPresets.h"
#include "SceneLibrary.h"

#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>

namespace globalcube
{
namespace cli
{
int Bench(const std::vector<std::string>& args);
int Picture(const std::vector<std::string>& args);

namespace
{
const char* const Usage = R"(usage:
  globalcube scene NAME -o OUT.vti [--size N] [--PARAMETER VALUE ...]
  globalcube solve IN.vti -o OUT.vti [--backend auto|opengl|cpu]
                   [--device auto|software|gpu] [--framebuffer R]
                   [--tolerance T] [--max-iterations N] [--albedo A]
                   [--opacity-unit-distance D] [--threads N] [--memory-limit MIB]
                   [--acceleration auto|jacobi|krylov|diffusion] [--json SUMMARY.json]
                   [--levels M] [--emission-threshold E] [--opacity-threshold O]
                   [--radiosity-threshold R] [--level-framebuffer R0,R1,...] [--final-gathers N]
                   [--hierarchy OUT.vtm] [--table OUT.csv] [--table-plot OUT.png]
                   [--accuracy draft|balanced|precise|reference|custom]
                   [--incident-radiation everywhere|non-empty]
  globalcube montecarlo IN.vti -o OUT.vti --histories N [--seed S] [--batches B]
                   [--albedo A] [--opacity-unit-distance D] [--threads N] [--json SUMMARY.json]
  globalcube bench flat [--sizes 32,64] [--framebuffer R] [--steps N] [--threads N]
  globalcube bench backends [--sizes 32,64] [--framebuffer R] [--steps N] [--threads N]
                   [--device auto|software|gpu]
  globalcube bench table1 [--scene lounge] [--size 64] [--framebuffer 16] [--levels 2]
                   [--threshold 0.1] [--csv table1.csv] [--plot table1.png]
  globalcube bench framebuffer [--scene haze-block] [--size 12] [--sizes 2,4,...,64]
                   [--reference 128] [--csv framebuffer.csv] [--plot framebuffer.png]
  globalcube bench threshold [--scene lounge] [--size 32] [--framebuffer 8] [--levels 2]
                   [--thresholds 0.3,...,0.03] [--csv threshold.csv] [--plot threshold.png]
                   (the studies also take --tolerance T, --threads N, --final-gathers N)
  globalcube bench albedo [--size 48] [--albedos 0.5,0.9,0.99,0.999] [--framebuffer 2]
                   [--methods jacobi,krylov,diffusion,auto] [--tolerance 1e-6] [--max-iterations 2000]
                   [--csv albedo.csv] [--plot albedo.png]
  globalcube bench accuracy [--scenes haze-block:8,wall:8,lounge:16:64] (NAME:SIZE[:R])
                   [--reference 128] [--groups framebuffer,tolerance,acceleration,hierarchy,
                   backend,preset] [--framebuffers 2,...,64] [--framebuffer 16]
                   [--tolerances 1e-2,...,1e-6] [--tolerance 1e-4] [--methods jacobi,auto,diffusion]
                   [--levels-list 1,2,3] [--thresholds 0.3,0.1,0.03] [--final-gathers 1,2]
                   [--device auto|software|gpu] [--monte-carlo NAME:HISTORIES] [--threads N]
                   [--csv accuracy.csv] [--plot accuracy.png]
  globalcube bench effects [--size 24] [--framebuffer 8] [--tolerance 1e-4] [--csv effects.csv]
                   [--plot effects.png]   each shortcut against the full model
  globalcube picture IN.vti ARRAY -o OUT.png [--view slice|volume] [--size PIXELS]
                   [--device auto|software|gpu]   rendered headless
                   slice: [--slice K] [--decades D] [--hierarchy H.vtm]  log colour scale,
                          the hierarchy's elements over it
                   volume: [--opacity ARRAY] [--exposure E (20)]  the radiosity volume-rendered
  globalcube scenes        list the scenes and their parameters
)";

std::string RequireOutput(const Options& options)
{
  if (!options.Has("-o"))
  {
    throw UsageError("missing -o OUT.vti");
  }
  return options.String("-o");
}

std::string RequireOneInput(const Options& options, const char* what)
{
  if (options.Positional().size() != 1)
  {
    throw UsageError(std::string("expected one ") + what);
  }
  return options.Positional()[0];
}

/**
 * Run @p filter on the image in @p input and write its output to @p output and, if @p json is not
 * empty, its summary (with @p convergence, if given) there. Any error throws before a file is
 * written.
 */
void RunOnFile(vtkGlobalCubeVolumeAlgorithm* filter, const std::string& command,
  const std::string& input, const std::string& output, const std::string& json,
  vtkTable* convergence)
{
  vtkSmartPointer<vtkImageData> image = ReadImage(input);
  filter->SetInputData(image);
  ErrorCollector errors;
  errors.Watch(filter);
  AttachProgressBar(filter, command);
  filter->Update();
  errors.ThrowIfError(command + " '" + input + "': ");
  WriteImage(filter->GetOutput(), output);
  if (!json.empty())
  {
    WriteText(json, SummaryJson(filter->GetOutput(), convergence));
  }
}

int ListScenes()
{
  for (const auto& entry : SceneLibrary::GetDescriptions())
  {
    std::cout << entry.first << " (default size " << SceneLibrary::GetDefaultSize(entry.first)
              << "): " << entry.second << "\n";
    for (const auto& parameter : SceneLibrary::GetDefaultParameters(entry.first))
    {
      std::cout << "    --" << parameter.first << " (default " << parameter.second << ")\n";
    }
  }
  return 0;
}

int Scene(const std::vector<std::string>& args)
{
  if (args.empty())
  {
    throw UsageError("expected a scene name (one of: " + vtkGlobalCubeScene::GetSceneNames() + ")");
  }
  const std::string name = args[0];
  std::map<std::string, double> defaults;
  try
  {
    defaults = SceneLibrary::GetDefaultParameters(name);
  }
  catch (const std::invalid_argument& error)
  {
    throw UsageError(error.what());
  }
  std::map<std::string, bool> known = { { "-o", true }, { "--size", true } };
  for (const auto& parameter : defaults)
  {
    known["--" + parameter.first] = true;
  }
  const Options options(std::vector<std::string>(args.begin() + 1, args.end()), known);
  const std::string output = RequireOutput(options);
  vtkNew<vtkGlobalCubeScene> scene;
  scene->SetSceneName(name.c_str());
  const long long size = options.Integer("--size", 0);
  if (size < 1 && options.Has("--size"))
  {
    throw UsageError("--size must be at least 1");
  }
  scene->SetSize(static_cast<int>(size));
  for (const auto& parameter : defaults)
  {
    if (options.Has("--" + parameter.first))
    {
      scene->SetParameter(parameter.first.c_str(), options.Number("--" + parameter.first, 0.0));
    }
  }
  ErrorCollector errors;
  errors.Watch(scene);
  scene->Update();
  errors.ThrowIfError("scene '" + name + "': ");
  WriteImage(scene->GetOutput(), output);
  return 0;
}

/// --levels, the oracles' thresholds, --final-gathers and --level-framebuffer.
void SetHierarchyOptions(const Options& options, vtkGlobalCubeRadiosity* filter)
{
  const long long levels = options.Integer("--levels", 0);
  if (levels < 0 || levels > 30)
  {
    throw UsageError("--levels must be between 0 and 30");
  }
  filter->SetHierarchyLevels(static_cast<int>(levels));
  const long long gathers = options.Integer("--final-gathers", filter->GetFinalGathers());
  if (gathers < 1 || gathers > 100)
  {
    throw UsageError("--final-gathers must be between 1 and 100");
  }
  filter->SetFinalGathers(static_cast<int>(gathers));
  const std::pair<const char*, void (vtkGlobalCubeRadiosity::*)(double)> thresholds[] = {
    { "--emission-threshold", &vtkGlobalCubeRadiosity::SetEmissionThreshold },
    { "--opacity-threshold", &vtkGlobalCubeRadiosity::SetOpacityThreshold },
    { "--radiosity-threshold", &vtkGlobalCubeRadiosity::SetRadiosityThreshold }
  };
  for (const auto& threshold : thresholds)
  {
    if (options.Has(threshold.first))
    {
      const double value = options.Number(threshold.first, 0.0);
      if (!(value >= 0.0) || !std::isfinite(value))
      {
        throw UsageError(std::string(threshold.first) + " must be a finite number >= 0");
      }
      (filter->*threshold.second)(value);
    }
  }
  std::istringstream sizes(options.String("--level-framebuffer"));
  std::string size;
  for (int level = 0; std::getline(sizes, size, ','); ++level)
  {
    char* end = nullptr;
    const long value = std::strtol(size.c_str(), &end, 10);
    if (size.empty() || *end != '\0' || value < globalcube::limits::MinimumFrameBufferSize ||
      value > globalcube::limits::MaximumFrameBufferSize)
    {
      throw UsageError("--level-framebuffer needs sizes between " +
        std::to_string(globalcube::limits::MinimumFrameBufferSize) + " and " +
        std::to_string(globalcube::limits::MaximumFrameBufferSize) +
        " per level, finest first (e.g. 64,32,16), not '" + size + "'");
    }
    filter->SetLevelFrameBufferSize(level, static_cast<int>(value));
  }
}

/// --accuracy (a preset fixes what the hand-set options would) and --incident-radiation.
void SetAccuracyOptions(const Options& options, vtkGlobalCubeRadiosity* filter)
{
  const globalcube::Accuracy accuracy = options.Choose("--accuracy", globalcube::Accuracy::Custom);
  const std::string name = globalcube::GetChoiceToken(accuracy);
  if (accuracy != globalcube::Accuracy::Custom)
  {
    for (const char* fixed :
      { "--framebuffer", "--tolerance", "--acceleration", "--levels", "--emission-threshold",
        "--opacity-threshold", "--radiosity-threshold", "--level-framebuffer", "--final-gathers" })
    {
      if (options.Has(fixed))
      {
        throw UsageError(std::string(fixed) + " is set by --accuracy " + name +
          "; use --accuracy custom to set it by hand");
      }
    }
  }
  filter->SetAccuracy(static_cast<int>(accuracy));
  const std::string where = options.String("--incident-radiation", "everywhere");
  if (where != "everywhere" && where != "non-empty")
  {
    throw UsageError("--incident-radiation must be everywhere or non-empty, not '" + where + "'");
  }
  filter->SetIncidentRadiationEverywhere(where == "everywhere");
}

int Solve(const std::vector<std::string>& args)
{
  const Options options(args,
    { { "-o", true }, { "--backend", true }, { "--framebuffer", true }, { "--tolerance", true },
      { "--max-iterations", true }, { "--albedo", true }, { "--opacity-unit-distance", true },
      { "--threads", true }, { "--memory-limit", true }, { "--json", true },
      { "--acceleration", true }, { "--device", true }, { "--levels", true },
      { "--accuracy", true }, { "--incident-radiation", true }, { "--emission-threshold", true },
      { "--opacity-threshold", true }, { "--radiosity-threshold", true },
      { "--level-framebuffer", true }, { "--hierarchy", true }, { "--table", true },
      { "--table-plot", true }, { "--final-gathers", true } });
  const std::string input = RequireOneInput(options, "input .vti file");
  const std::string output = RequireOutput(options);
  vtkNew<vtkGlobalCubeRadiosity> filter;
  filter->SetAcceleration(
    static_cast<int>(options.Choose("--acceleration", globalcube::Acceleration::Auto)));
  filter->SetBackend(static_cast<int>(options.Choose("--backend", globalcube::Backend::Auto)));
  filter->SetDevice(static_cast<int>(options.Choose("--device", globalcube::Device::Auto)));
  const long long framebuffer = options.Integer("--framebuffer", filter->GetFrameBufferSize());
  if (framebuffer < globalcube::limits::MinimumFrameBufferSize ||
    framebuffer > globalcube::limits::MaximumFrameBufferSize)
  {
    throw UsageError("--framebuffer must be between " +
      std::to_string(globalcube::limits::MinimumFrameBufferSize) + " and " +
      std::to_string(globalcube::limits::MaximumFrameBufferSize));
  }
  filter->SetFrameBufferSize(static_cast<int>(framebuffer));
  const double tolerance = options.Number("--tolerance", filter->GetConvergenceTolerance());
  if (!(tolerance > 0.0 && tolerance < 1.0))
  {
    throw UsageError("--tolerance must be in (0, 1)");
  }
  filter->SetConvergenceTolerance(tolerance);
  const long long iterations = options.Integer("--max-iterations", filter->GetMaximumIterations());
  if (iterations < 1 || iterations > 1000000000)
  {
    throw UsageError("--max-iterations must be at least 1");
  }
  filter->SetMaximumIterations(static_cast<int>(iterations));
  const double albedo = options.Number("--albedo", filter->GetAlbedo());
  if (!(albedo >= 0.0 && albedo <= 1.0))
  {
    throw UsageError("--albedo must be in [0, 1]");
  }
  filter->SetAlbedo(albedo);
  const double unit = options.Number("--opacity-unit-distance", 0.0);
  if (unit < 0.0)
  {
    throw UsageError("--opacity-unit-distance must be >= 0");
  }
  filter->SetOpacityUnitDistance(unit);
  const long long threads = options.Integer("--threads", 0);
  if (threads < 0 || threads > 4096)
  {
    throw UsageError("--threads must be between 0 and 4096");
  }
  filter->SetNumberOfThreads(static_cast<int>(threads));
  const double memory = options.Number("--memory-limit", 0.0);
  if (memory < 0.0)
  {
    throw UsageError("--memory-limit must be >= 0");
  }
  filter->SetMemoryLimit(memory);
  SetHierarchyOptions(options, filter);
  SetAccuracyOptions(options, filter);

  RunOnFile(
    filter, "solve", input, output, options.String("--json"), filter->GetConvergenceOutput());
  if (options.Has("--hierarchy"))
  {
    WriteMultiBlock(filter->GetHierarchyOutput(), options.String("--hierarchy"));
  }
  vtkTable* table = filter->GetConvergenceOutput();
  if (options.Has("--table"))
  {
    WriteText(options.String("--table"), TableCsv(table));
  }
  if (options.Has("--table-plot"))
  {
    std::vector<int> levels;
    std::vector<double> seconds;
    std::vector<double> updates;
    for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
    {
      levels.push_back(table->GetValueByName(row, "Level").ToInt());
      seconds.push_back(table->GetValueByName(row, "Seconds").ToDouble());
      updates.push_back(table->GetValueByName(row, "MaxUpdate").ToDouble());
    }
    ConvergencePlot(levels, seconds, updates).Write(options.String("--table-plot"));
  }
  return 0;
}

int MonteCarloCommand(const std::vector<std::string>& args)
{
  const Options options(args,
    { { "-o", true }, { "--histories", true }, { "--seed", true }, { "--batches", true },
      { "--albedo", true }, { "--opacity-unit-distance", true }, { "--threads", true },
      { "--json", true } });
  const std::string input = RequireOneInput(options, "input .vti file");
  const std::string output = RequireOutput(options);
  if (!options.Has("--histories"))
  {
    throw UsageError("missing --histories N");
  }
  vtkNew<vtkGlobalCubeMonteCarlo> filter;
  const long long histories = options.Integer("--histories", 0);
  const long long seed = options.Integer("--seed", 1);
  const long long batches = options.Integer("--batches", 16);
  const double albedo = options.Number("--albedo", filter->GetAlbedo());
  const double unit = options.Number("--opacity-unit-distance", 0.0);
  const long long threads = options.Integer("--threads", 0);
  if (histories < 1 || seed < 0 || batches < 2 || batches > 100000 ||
    !(albedo >= 0.0 && albedo <= 1.0) || unit < 0.0 || threads < 0 || threads > 4096)
  {
    throw UsageError("need --histories >= 1, --seed >= 0, 2 <= --batches <= 100000, --albedo in "
                     "[0, 1], --opacity-unit-distance >= 0, 0 <= --threads <= 4096");
  }
  filter->SetHistories(histories);
  filter->SetSeed(static_cast<vtkTypeUInt64>(seed));
  filter->SetBatches(static_cast<int>(batches));
  filter->SetAlbedo(albedo);
  filter->SetOpacityUnitDistance(unit);
  filter->SetNumberOfThreads(static_cast<int>(threads));
  RunOnFile(filter, "montecarlo", input, output, options.String("--json"), nullptr);
  return 0;
}
} // namespace
} // namespace cli
} // namespace globalcube

int main(int argc, char* argv[])
{
  using namespace globalcube::cli;
  // Errors are collected from the algorithms (ErrorCollector) and printed as one line each.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help")
  {
    std::cout << Usage;
    return args.empty() ? 1 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try
  {
    if (args[0] == "scene")
    {
      return Scene(rest);
    }
    if (args[0] == "scenes")
    {
      return ListScenes();
    }
    if (args[0] == "solve")
    {
      return Solve(rest);
    }
    if (args[0] == "montecarlo")
    {
      return MonteCarloCommand(rest);
    }
    if (args[0] == "bench")
    {
      return Bench(rest);
    }
    if (args[0] == "picture")
    {
      return Picture(rest);
    }
    throw UsageError("unknown command '" + args[0] + "' (see globalcube --help)");
  }
  catch (const UsageError& error)
  {
    std::cerr << "globalcube: error: " << error.what() << "\n";
    return 1;
  }
  catch (const std::exception& error)
  {
    std::cerr << "globalcube: error: " << error.what() << "\n";
    return 1;
  }
}
