// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FilterRun.h
 * A filter of the command line (a vtkGlobalCubeVolumeAlgorithm) run from a .vti file to a .vti
 * file: the options every such run has, and the run.
 */
#ifndef globalcube_FilterRun_h
#define globalcube_FilterRun_h

#include <vtk_cli11.h>

#include <string>

class vtkGlobalCubeVolumeAlgorithm;
class vtkTable;

namespace globalcube
{
namespace cli
{

/// The files of a run: the input image, the output image and the run summary (none if empty).
struct FilterFiles
{
  std::string Input;
  std::string Output;
  std::string Json;
};

/**
 * The options of every run of @p filter: the files (IN.vti, -o OUT.vti described as @p result,
 * --json) into @p files, and the properties of vtkGlobalCubeVolumeAlgorithm (--albedo,
 * --opacity-unit-distance, --threads) set on @p filter when given.
 */
void AddFilterOptions(CLI::App& command, FilterFiles& files, vtkGlobalCubeVolumeAlgorithm* filter,
  const std::string& result);

/**
 * Run @p filter on the image in files.Input, with a progress bar labelled @p command, and write
 * its output to files.Output and, if files.Json is not empty, its run summary (RunSummary.h, with
 * @p convergence if given) there. Any error throws UsageError before a file is written.
 */
void RunFilterOnFile(vtkGlobalCubeVolumeAlgorithm* filter, const std::string& command,
  const FilterFiles& files, vtkTable* convergence);

} // namespace cli
} // namespace globalcube

#endif
