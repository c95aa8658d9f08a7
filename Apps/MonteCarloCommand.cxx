// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube montecarlo IN.vti -o OUT.vti --histories N`: the Monte Carlo reference
 * (vtkGlobalCubeMonteCarlo) on a file, with its run summary (--json).
 */
#include "Commands.h"

#include "CommandLine.h"
#include "FilterRun.h"

#include "vtkGlobalCubeMonteCarlo.h"

#include <vtkNew.h>

#include <memory>

namespace globalcube
{
namespace cli
{
namespace
{
struct MonteCarloRun
{
  vtkNew<vtkGlobalCubeMonteCarlo> Filter;
  FilterFiles Files;
};
} // namespace

void AddMonteCarloCommand(CLI::App& program)
{
  auto run = std::make_shared<MonteCarloRun>();
  CLI::App* montecarlo =
    AddCommand(program, "montecarlo", "The Monte Carlo reference of G (vtkGlobalCubeMonteCarlo).",
      [run]() { RunFilterOnFile(run->Filter, "montecarlo", run->Files, nullptr); });
  vtkGlobalCubeMonteCarlo* filter = run->Filter;
  using Filter = vtkGlobalCubeMonteCarlo;
  AddFilterOptions(
    *montecarlo, run->Files, filter, "the estimate: IncidentRadiation and its error");
  AddSetting(*montecarlo, "--histories", filter, &Filter::SetHistories, filter->GetHistories(),
    "photon bundles per channel")
    ->required()
    ->check(AtLeast(1));
  AddSetting(*montecarlo, "--seed", filter, &Filter::SetSeed, filter->GetSeed(),
    "the random number generator's seed");
  AddSetting(*montecarlo, "--batches", filter, &Filter::SetBatches, filter->GetBatches(),
    "independent batches, whose spread is the standard error")
    ->check(Between(2, 100000));
}

} // namespace cli
} // namespace globalcube
