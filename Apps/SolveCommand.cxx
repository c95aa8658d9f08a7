// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube solve IN.vti -o OUT.vti`: vtkGlobalCubeRadiosity on a file, its options the filter's
 * properties, with the run summary (--json), the hierarchy (--hierarchy), the convergence table
 * (--table) and its plot (--table-plot).
 */
#include "Commands.h"

#include "CommandLine.h"
#include "Files.h"
#include "FilterRun.h"
#include "Plot.h"

#include "vtkGlobalCubeRadiosity.h"

#include <vtkNew.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <memory>

namespace globalcube
{
/// Where `solve --incident-radiation` computes G.
enum class IncidentRadiation
{
  Everywhere, ///< in every voxel
  NonEmpty    ///< only in the voxels of non-zero opacity
};

template <>
struct ChoiceNames<IncidentRadiation>
{
  static constexpr std::array<const char*, 2> Names = { "Everywhere", "Non-empty" };
};

namespace cli
{
namespace
{
struct SolveRun
{
  CLI::App* Command = nullptr;
  vtkNew<vtkGlobalCubeRadiosity> Filter;
  FilterFiles Files;
  std::string Hierarchy;
  std::string Table;
  std::string TablePlot;
  Backend TheBackend = static_cast<Backend>(Filter->GetBackend());
  Device TheDevice = static_cast<Device>(Filter->GetDevice());
  Acceleration TheAcceleration = static_cast<Acceleration>(Filter->GetAcceleration());
  DirectLighting TheDirectLight = static_cast<DirectLighting>(Filter->GetDirectLight());
  Accuracy TheAccuracy = static_cast<Accuracy>(Filter->GetAccuracy());
  IncidentRadiation Where = IncidentRadiation::Everywhere;
};

/// The options that an accuracy preset sets.
const char* const PresetOptions[] = { "--framebuffer", "--tolerance", "--acceleration", "--levels",
  "--emission-threshold", "--opacity-threshold", "--radiosity-threshold", "--level-framebuffer",
  "--final-gathers", "--gather-levels", "--gather-footprint" };

void Solve(SolveRun& run)
{
  vtkGlobalCubeRadiosity* filter = run.Filter;
  if (run.TheAccuracy != Accuracy::Custom)
  {
    for (const char* fixed : PresetOptions)
    {
      if (run.Command->count(fixed) > 0)
      {
        throw UsageError(std::string(fixed) + " is set by --accuracy " +
          GetChoiceToken(run.TheAccuracy) + "; use --accuracy custom to set it by hand");
      }
    }
  }
  filter->SetBackend(static_cast<int>(run.TheBackend));
  filter->SetDevice(static_cast<int>(run.TheDevice));
  filter->SetAcceleration(static_cast<int>(run.TheAcceleration));
  filter->SetDirectLight(static_cast<int>(run.TheDirectLight));
  filter->SetAccuracy(static_cast<int>(run.TheAccuracy));
  filter->SetIncidentRadiationEverywhere(run.Where == IncidentRadiation::Everywhere);

  vtkTable* table = filter->GetConvergenceOutput();
  RunFilterOnFile(filter, "solve", run.Files, table);
  if (!run.Hierarchy.empty())
  {
    WriteMultiBlock(filter->GetHierarchyOutput(), run.Hierarchy);
  }
  if (!run.Table.empty())
  {
    WriteCsv(table, run.Table);
  }
  if (!run.TablePlot.empty())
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
    ConvergencePlot(levels, seconds, updates).Write(run.TablePlot);
  }
}
} // namespace

void AddSolveCommand(CLI::App& program)
{
  auto run = std::make_shared<SolveRun>();
  CLI::App* solve = AddCommand(program, "solve",
    "Solve a scene with the global cube (vtkGlobalCubeRadiosity's properties).",
    [run]() { Solve(*run); });
  run->Command = solve;
  vtkGlobalCubeRadiosity* filter = run->Filter;
  using Filter = vtkGlobalCubeRadiosity;
  AddFilterOptions(*solve, run->Files, filter,
    "the result: Radiosity, RadiosityFaces, IncidentRadiation, AbsorbedPower");

  AddChoiceOption(*solve, "--accuracy", run->TheAccuracy,
    "a preset of the settings that trade accuracy for time (docs/accuracy.md); custom: as set");
  AddSetting(*solve, "--framebuffer", filter, &Filter::SetFrameBufferSize,
    filter->GetFrameBufferSize(), "R: each face of the global cube has R x R pixels")
    ->check(Between(limits::MinimumFrameBufferSize, limits::MaximumFrameBufferSize));
  AddSetting(*solve, "--tolerance", filter, &Filter::SetConvergenceTolerance,
    filter->GetConvergenceTolerance(), "the largest relative update of a converged sweep")
    ->check(Interval('(', 0, 1, ')'));
  AddSetting(*solve, "--max-iterations", filter, &Filter::SetMaximumIterations,
    filter->GetMaximumIterations(), "sweeps at most")
    ->check(AtLeast(1));
  AddSetting(*solve, "--gather-levels", filter, &Filter::SetGatherLevels, filter->GetGatherLevels(),
    "levels of cells a ray samples, the voxels counted (1: single-level)")
    ->check(Between(limits::MinimumGatherLevels, limits::MaximumGatherLevels));
  AddSetting(*solve, "--gather-footprint", filter, &Filter::SetGatherFootprint,
    filter->GetGatherFootprint(),
    "pixel footprints per coarse cell where a ray starts to sample it")
    ->check(Between(limits::MinimumGatherFootprint, limits::MaximumGatherFootprint));
  AddChoiceOption(*solve, "--acceleration", run->TheAcceleration, "how the relaxation converges");
  AddChoiceOption(*solve, "--direct-light", run->TheDirectLight,
    "the light straight from the emitters by rays aimed at them (auto: where emission is compact)");

  AddChoiceOption(*solve, "--backend", run->TheBackend, "where the sweeps run");
  AddChoiceOption(*solve, "--device", run->TheDevice, "the OpenGL backend's device");
  AddSetting(*solve, "--memory-limit", filter, &Filter::SetMemoryLimit, filter->GetMemoryLimit(),
    "MiB the run may take (0: the available memory)")
    ->check(AtLeast(0));

  AddChoiceOption(*solve, "--incident-radiation", run->Where, "the voxels whose G is computed");

  AddSetting(*solve, "--levels", filter, &Filter::SetHierarchyLevels, filter->GetHierarchyLevels(),
    "hierarchy levels above the voxels (0: the flat global cube)")
    ->check(AtLeast(0));
  AddSetting(*solve, "--emission-threshold", filter, &Filter::SetEmissionThreshold,
    filter->GetEmissionThreshold(), "the static oracle's Source detail, of the largest Source")
    ->check(AtLeast(0));
  AddSetting(*solve, "--opacity-threshold", filter, &Filter::SetOpacityThreshold,
    filter->GetOpacityThreshold(), "the static oracle's opacity detail")
    ->check(AtLeast(0));
  AddSetting(*solve, "--radiosity-threshold", filter, &Filter::SetRadiosityThreshold,
    filter->GetRadiosityThreshold(), "the dynamic oracle's face difference, of the range")
    ->check(AtLeast(0));
  solve
    ->add_option_function<std::vector<int>>(
      "--level-framebuffer",
      [filter](const std::vector<int>& sizes)
      {
        for (std::size_t level = 0; level < sizes.size(); ++level)
        {
          filter->SetLevelFrameBufferSize(static_cast<int>(level), sizes[level]);
        }
      },
      "R per level, finest first (e.g. 64,32,16; default R / 2^level, at least 2)")
    ->delimiter(',')
    ->check(NumberOf<int>())
    ->check(Between(limits::MinimumFrameBufferSize, limits::MaximumFrameBufferSize));
  AddSetting(*solve, "--final-gathers", filter, &Filter::SetFinalGathers, filter->GetFinalGathers(),
    "sweeps of every voxel after a hierarchical solve")
    ->check(Between(limits::MinimumFinalGathers, limits::MaximumFinalGathers));

  solve->add_option("--hierarchy", run->Hierarchy, "the element hierarchy")->type_name("OUT.vtm");
  solve->add_option("--table", run->Table, "the convergence table, a row per relaxation step")
    ->type_name("OUT.csv");
  solve->add_option("--table-plot", run->TablePlot, "the convergence table's plot")
    ->type_name("OUT.png");
}

} // namespace cli
} // namespace globalcube
