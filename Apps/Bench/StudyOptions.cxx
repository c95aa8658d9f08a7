// SPDX-License-Identifier: BSD-3-Clause
#include "StudyOptions.h"

#include "CommandLine.h"

#include "SceneLibrary.h"

namespace globalcube
{
namespace bench
{

CLI::Option* AddThreadsOption(CLI::App& command, int& threads)
{
  return cli::AddOption(command, "--threads", threads, "CPU threads (0: all)")
    ->check(cli::Between(0, cli::MaximumThreads));
}

CLI::Option* AddToleranceOption(CLI::App& command, double& tolerance)
{
  return cli::AddOption(
    command, "--tolerance", tolerance, "the largest relative update of a converged sweep")
    ->check(cli::Interval('(', 0, 1, ')'));
}

CLI::Option* AddFrameBufferOption(
  CLI::App& command, const std::string& name, int& size, const std::string& help)
{
  return cli::AddOption(command, name, size, help)
    ->check(cli::Between(limits::MinimumFrameBufferSize, limits::MaximumFrameBufferSize));
}

CLI::Option* AddGridSizesOption(CLI::App& command, std::vector<int>& sizes)
{
  return cli::AddOption(
    command, "--sizes", sizes, "voxels along each axis of haze-block, a run each")
    ->check(cli::Between(1, limits::MaximumSceneSize));
}

void AddSceneOptions(CLI::App& command, SceneChoice& scene)
{
  cli::AddOption(command, "--scene", scene.Name, "the scene (globalcube scenes lists them)");
  cli::AddOption(command, "--size", scene.Size, "voxels along each axis")
    ->check(cli::Between(1, limits::MaximumSceneSize));
}

Medium MakeScene(const std::string& name, int size)
{
  try
  {
    return ToMedium(SceneLibrary::Make(name, size));
  }
  catch (const std::invalid_argument& error)
  {
    throw cli::UsageError(error.what());
  }
}

} // namespace bench
} // namespace globalcube
