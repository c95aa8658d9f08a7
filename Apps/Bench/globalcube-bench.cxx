// SPDX-License-Identifier: BSD-3-Clause
/**
 * globalcube-bench: the studies behind docs/benchmarks.md and docs/accuracy.md (Studies.h), each
 * measured in one run on this machine, so that ratios between its rows are meaningful, and
 * reported as a CSV table (docs/data/ keeps those of the docs) and a PNG plot.
 */
#include "Studies.h"

#include "CommandLine.h"

#include <vtkLogger.h>
#include <vtkOutputWindow.h>

int main(int argc, char* argv[])
{
  using namespace globalcube;
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  CLI::App program("The studies of the global cube: each prints its rows as it measures them and "
                   "writes them as CSV with a PNG plot.",
    "globalcube-bench");
  program.footer("Every error prints one line and exits with status 1.");
  bench::AddSweepStudies(program);
  bench::AddHierarchyStudies(program);
  bench::AddAlbedoStudy(program);
  bench::AddAccuracyStudy(program);
  bench::AddEffectsStudy(program);
  bench::AddMonteCarloStudy(program);
  bench::AddMpiStudy(program);
  bench::AddScaleStudy(program);
  return cli::RunCommandLine(program, argc, argv);
}
