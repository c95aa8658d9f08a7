// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube scene NAME -o OUT.vti [--size N] [--PARAMETER VALUE ...]` (vtkGlobalCubeScene) and
 * `globalcube scenes`, the scenes with their parameters (SceneLibrary.h).
 */
#include "Commands.h"

#include "CommandLine.h"
#include "ErrorCollector.h"
#include "Files.h"

#include "SceneLibrary.h"
#include "vtkGlobalCubeScene.h"

#include <vtkImageData.h>
#include <vtkNew.h>

#include <iostream>
#include <map>
#include <memory>

namespace globalcube
{
namespace cli
{
namespace
{
struct SceneRun
{
  std::string Name;
  std::string Output;
  int Size = 0;
  std::map<std::string, double> Parameters; ///< those given, by name
};

void MakeScene(const SceneRun& run)
{
  // The scene says which names and parameters it has (SceneLibrary::Make).
  vtkNew<vtkGlobalCubeScene> scene;
  scene->SetSceneName(run.Name.c_str());
  scene->SetSize(run.Size);
  for (const auto& parameter : run.Parameters)
  {
    scene->SetParameter(parameter.first.c_str(), parameter.second);
  }
  UpdateOrThrow(scene, "scene '" + run.Name + "': ");
  WriteImage(scene->GetOutput(), run.Output);
}

void ListScenes()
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
}
} // namespace

void AddSceneCommands(CLI::App& program)
{
  auto run = std::make_shared<SceneRun>();
  CLI::App* scene = AddCommand(
    program, "scene", "Generate a procedural scene (see: scenes).", [run]() { MakeScene(*run); });
  scene->add_option("NAME", run->Name, "the scene: " + vtkGlobalCubeScene::GetSceneNames())
    ->required();
  scene->add_option("-o", run->Output, "the scene's image")->required()->type_name("OUT.vti");
  AddOption(*scene, "--size", run->Size, "voxels along each axis (0: the scene's own)")
    ->check(Between(1, limits::MaximumSceneSize));
  // Every scene's parameters, each once: the scenes that take it and their defaults in its help.
  std::map<std::string, std::string> parameters;
  for (const auto& entry : SceneLibrary::GetDescriptions())
  {
    for (const auto& parameter : SceneLibrary::GetDefaultParameters(entry.first))
    {
      std::string& help = parameters[parameter.first];
      help += (help.empty() ? "a parameter of " : ", ") + entry.first + " (default " +
        FormatNumber(parameter.second) + ")";
    }
  }
  for (const auto& parameter : parameters)
  {
    const std::string name = parameter.first;
    scene
      ->add_option_function<double>(
        "--" + name, [run, name](const double& value) { run->Parameters[name] = value; },
        parameter.second)
      ->check(NumberOf<double>());
  }

  AddCommand(program, "scenes", "List the scenes and their parameters.", ListScenes);
}

} // namespace cli
} // namespace globalcube
