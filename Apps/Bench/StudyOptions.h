// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file StudyOptions.h
 * The options that several studies take, with their checks.
 */
#ifndef globalcube_bench_StudyOptions_h
#define globalcube_bench_StudyOptions_h

#include "Medium.h"

#include <vtk_cli11.h>

#include <string>
#include <vector>

namespace globalcube
{
namespace bench
{

/// --threads into @p threads (0: all the machine's).
CLI::Option* AddThreadsOption(CLI::App& command, int& threads);
/// --tolerance into @p tolerance, the largest relative update of a converged sweep.
CLI::Option* AddToleranceOption(CLI::App& command, double& tolerance);
/// @p name (--framebuffer, --reference) into @p size, a frame-buffer size R.
CLI::Option* AddFrameBufferOption(
  CLI::App& command, const std::string& name, int& size, const std::string& help);
/// --sizes into @p sizes, grid sizes of the haze-block scene.
CLI::Option* AddGridSizesOption(CLI::App& command, std::vector<int>& sizes);

/// A scene of the library (SceneLibrary.h) at a size.
struct SceneChoice
{
  std::string Name;
  int Size = 0;
};
/// --scene and --size into @p scene (its defaults as they are).
void AddSceneOptions(CLI::App& command, SceneChoice& scene);
/// The medium of scene @p name at @p size (0: the scene's own); an unknown scene throws UsageError.
Medium MakeScene(const std::string& name, int size);

} // namespace bench
} // namespace globalcube

#endif
