// SPDX-License-Identifier: BSD-3-Clause
/**
 * The globalcube command: procedural scenes, the global cube solve, the Monte Carlo reference and
 * pictures of the results. Every error prints one line and exits with status 1; no output file is
 * left behind by a failed run. (The studies behind docs/ are `globalcube-bench`, Bench/.)
 */
#include "CommandLine.h"
#include "Commands.h"

#include <vtkLogger.h>
#include <vtkOutputWindow.h>

int main(int argc, char* argv[])
{
  using namespace globalcube::cli;
  // Errors are collected from the algorithms (ErrorCollector) and printed as one line each.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  CLI::App program("Volume radiosity with the hierarchical global cube.", "globalcube");
  program.footer("Every error prints one line and exits with status 1; a failed run leaves no "
                 "output file behind.");
  AddSceneCommands(program);
  AddSolveCommand(program);
  AddMonteCarloCommand(program);
  AddPictureCommand(program);
  return RunCommandLine(program, argc, argv);
}
