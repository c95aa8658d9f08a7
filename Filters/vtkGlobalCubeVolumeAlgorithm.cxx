// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeVolumeAlgorithm.h"

#include "vtkGlobalCubeControllerDistribution.h"
#include "vtkGlobalCubeInputConversion.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <cmath>
#include <sstream>

vtkGlobalCubeVolumeAlgorithm::vtkGlobalCubeVolumeAlgorithm()
{
  const char* const names[] = { "Source", "Opacity", "Albedo", "Anisotropy" };
  for (int idx = 0; idx < 4; ++idx)
  {
    this->SetInputArrayToProcess(
      idx, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, names[idx]);
  }
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkGlobalCubeVolumeAlgorithm::~vtkGlobalCubeVolumeAlgorithm()
{
  this->SetController(nullptr);
}

vtkCxxSetObjectMacro(vtkGlobalCubeVolumeAlgorithm, Controller, vtkMultiProcessController);

std::unique_ptr<vtkGlobalCubeControllerDistribution>
vtkGlobalCubeVolumeAlgorithm::MakeDistribution() const
{
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
  {
    return std::make_unique<vtkGlobalCubeControllerDistribution>(this->Controller);
  }
  return nullptr;
}

int vtkGlobalCubeVolumeAlgorithm::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Only the image output (port 0) has an extent; any further outputs are not images.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    if (port == 0)
    {
      outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(),
        inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      // A piece request (a parallel pipeline) becomes the extent of that piece, which the output
      // is cropped to (KeepRequestedPiece); the input is always the whole volume.
      outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
    }
    else
    {
      outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    }
  }
  return 1;
}

int vtkGlobalCubeVolumeAlgorithm::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every voxel sees the whole volume: always ask for all of it, in every process of a parallel
  // pipeline (a piece request would make a reader split the volume by itself).
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

void vtkGlobalCubeVolumeAlgorithm::KeepRequestedPiece(
  vtkImageData* output, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (output->GetNumberOfPoints() > 0 &&
    outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    output->Crop(outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()));
  }
}

std::string vtkGlobalCubeVolumeAlgorithm::RangeProblem(
  const char* name, double value, bool valid, const std::string& requirement)
{
  if (valid)
  {
    return std::string();
  }
  std::ostringstream text;
  text << name << " " << value << " must be " << requirement;
  return text.str();
}

std::string vtkGlobalCubeVolumeAlgorithm::CheckProperties() const
{
  for (const std::string& problem :
    { RangeProblem("OpacityUnitDistance", this->OpacityUnitDistance,
        std::isfinite(this->OpacityUnitDistance) && this->OpacityUnitDistance >= 0.0,
        "finite and >= 0 (0: the mean voxel spacing)"),
      RangeProblem("Albedo", this->Albedo, this->Albedo >= 0.0 && this->Albedo <= 1.0, "in [0, 1]"),
      RangeProblem("NumberOfThreads", this->NumberOfThreads, this->NumberOfThreads >= 0,
        ">= 0 (0: every core)") })
  {
    if (!problem.empty())
    {
      return problem;
    }
  }
  return std::string();
}

vtkDataArray* vtkGlobalCubeVolumeAlgorithm::GetVoxelArray(
  int idx, vtkInformationVector** inputVector, int& association)
{
  vtkDataArray* array = this->GetInputArrayToProcess(idx, inputVector, association);
  vtkInformation* selection = this->GetInputArrayInformation(idx);
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  if (array || !input || !selection->Has(vtkDataObject::FIELD_NAME()))
  {
    return array;
  }
  // A voxel array is point or cell data: the name alone selects it.
  const char* name = selection->Get(vtkDataObject::FIELD_NAME());
  for (int where :
    { vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataObject::FIELD_ASSOCIATION_CELLS })
  {
    array = input
              ->GetAttributesAsFieldData(where == vtkDataObject::FIELD_ASSOCIATION_POINTS
                  ? vtkDataObject::POINT
                  : vtkDataObject::CELL)
              ->GetArray(name);
    if (array)
    {
      association = where;
      return array;
    }
  }
  return nullptr;
}

bool vtkGlobalCubeVolumeAlgorithm::ReadMedium(
  vtkInformationVector** inputVector, globalcube::Medium& medium, vtkGlobalCubeInputLayout& layout)
{
  const std::string invalid = this->CheckProperties();
  if (!invalid.empty())
  {
    vtkErrorMacro(<< invalid);
    return false;
  }
  vtkGlobalCubeInputArrays arrays;
  arrays.Source = this->GetVoxelArray(0, inputVector, arrays.SourceAssociation);
  arrays.Opacity = this->GetVoxelArray(1, inputVector, arrays.OpacityAssociation);
  arrays.Albedo = this->GetVoxelArray(2, inputVector, arrays.AlbedoAssociation);
  arrays.Anisotropy = this->GetVoxelArray(3, inputVector, arrays.AnisotropyAssociation);
  const std::string problem = vtkGlobalCubeConvertInput(vtkImageData::GetData(inputVector[0]),
    arrays, this->Albedo, this->OpacityUnitDistance, medium, layout);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  return true;
}

void vtkGlobalCubeVolumeAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpacityUnitDistance: " << this->OpacityUnitDistance << "\n";
  os << indent << "Albedo: " << this->Albedo << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
