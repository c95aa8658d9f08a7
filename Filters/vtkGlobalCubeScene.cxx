// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeScene.h"

#include "vtkGlobalCubeInputConversion.h"

#include "SceneLibrary.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <stdexcept>

vtkStandardNewMacro(vtkGlobalCubeScene);

vtkGlobalCubeScene::vtkGlobalCubeScene()
{
  this->SetNumberOfInputPorts(0);
}

vtkGlobalCubeScene::~vtkGlobalCubeScene() = default;

void vtkGlobalCubeScene::SetParameter(const char* name, double value)
{
  auto it = this->Parameters.find(name);
  if (it == this->Parameters.end() || it->second != value)
  {
    this->Parameters[name] = value;
    this->Modified();
  }
}

void vtkGlobalCubeScene::ClearParameters()
{
  if (!this->Parameters.empty())
  {
    this->Parameters.clear();
    this->Modified();
  }
}

std::string vtkGlobalCubeScene::GetSceneNames()
{
  std::string names;
  for (const auto& entry : globalcube::SceneLibrary::GetDescriptions())
  {
    names += (names.empty() ? "" : " ") + entry.first;
  }
  return names;
}

int vtkGlobalCubeScene::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  int size = this->Size;
  if (size < 0 || size > 1024)
  {
    vtkErrorMacro(<< "Size " << size << " must be between 0 and 1024 (0: the scene's default)");
    return 0;
  }
  try
  {
    if (size == 0)
    {
      size = globalcube::SceneLibrary::GetDefaultSize(this->SceneName);
    }
  }
  catch (const std::invalid_argument& error)
  {
    vtkErrorMacro(<< error.what());
    return 0;
  }
  const int extent[6] = { 0, size - 1, 0, size - 1, 0, size - 1 };
  outputVector->GetInformationObject(0)->Set(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkGlobalCubeScene::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  globalcube::SceneArrays scene;
  try
  {
    scene = globalcube::SceneLibrary::Make(this->SceneName, this->Size, this->Parameters);
  }
  catch (const std::invalid_argument& error)
  {
    vtkErrorMacro(<< error.what());
    return 0;
  }
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->SetDimensions(scene.Extent.data());
  output->SetSpacing(scene.Spacing.data());
  output->SetOrigin(scene.Origin.data());
  vtkPointData* pointData = output->GetPointData();
  vtkGlobalCubeAddVoxelArray(pointData, "Source", scene.Source, scene.Channels);
  vtkGlobalCubeAddVoxelArray(pointData, "Opacity", scene.Opacity, scene.Channels);
  vtkGlobalCubeAddVoxelArray(pointData, "Albedo", scene.Albedo, scene.Channels);
  if (!scene.Anisotropy.empty())
  {
    vtkGlobalCubeAddVoxelArray(pointData, "Anisotropy", scene.Anisotropy, scene.Channels);
  }
  output->GetPointData()->SetActiveScalars("Source");
  return 1;
}

void vtkGlobalCubeScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SceneName: " << this->SceneName << "\n";
  os << indent << "Size: " << this->Size << "\n";
  for (const auto& entry : this->Parameters)
  {
    os << indent << "Parameter " << entry.first << ": " << entry.second << "\n";
  }
}
