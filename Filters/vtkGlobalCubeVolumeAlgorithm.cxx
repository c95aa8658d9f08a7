// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeVolumeAlgorithm.h"

#include "vtkGlobalCubeControllerDistribution.h"
#include "vtkGlobalCubeInputConversion.h"

#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtksys/SystemInformation.hxx>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <vector>

namespace
{
/// FNV-1a of the medium's grid and arrays: equal on processes that read the same volume.
unsigned long long Fingerprint(const globalcube::Medium& medium)
{
  unsigned long long hash = 14695981039346656037ULL;
  const auto add = [&hash](const void* data, std::size_t bytes)
  {
    const unsigned char* byte = static_cast<const unsigned char*>(data);
    for (std::size_t n = 0; n < bytes; ++n)
    {
      hash = (hash ^ byte[n]) * 1099511628211ULL;
    }
  };
  const int channels = medium.GetNumberOfChannels();
  add(medium.GetExtent().data(), sizeof(int) * 3);
  add(medium.GetSpacing().data(), sizeof(double) * 3);
  add(&channels, sizeof(channels));
  for (const std::vector<float>* values :
    { &medium.Extinction, &medium.Albedo, &medium.Emission, &medium.Anisotropy })
  {
    add(values->data(), sizeof(float) * values->size());
  }
  return hash;
}
} // namespace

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
  std::string problem = this->CheckProperties();
  if (problem.empty())
  {
    vtkGlobalCubeInputArrays arrays;
    arrays.Source = this->GetVoxelArray(0, inputVector, arrays.SourceAssociation);
    arrays.Opacity = this->GetVoxelArray(1, inputVector, arrays.OpacityAssociation);
    arrays.Albedo = this->GetVoxelArray(2, inputVector, arrays.AlbedoAssociation);
    arrays.Anisotropy = this->GetVoxelArray(3, inputVector, arrays.AnisotropyAssociation);
    problem = vtkGlobalCubeConvertInput(vtkImageData::GetData(inputVector[0]), arrays,
      this->Albedo, this->OpacityUnitDistance, medium, layout);
  }
  problem = this->AgreeOnInput(problem, medium);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  return true;
}

std::string vtkGlobalCubeVolumeAlgorithm::AgreeOnInput(
  const std::string& problem, const globalcube::Medium& medium) const
{
  const std::string anyProblem = this->AgreeOnProblem(problem);
  if (!anyProblem.empty() || !this->Controller || this->Controller->GetNumberOfProcesses() < 2)
  {
    return anyProblem;
  }
  // The processes divide the work on one medium: it must be the same on all of them.
  const unsigned long long mine = Fingerprint(medium);
  unsigned long long lowest = 0;
  unsigned long long highest = 0;
  this->Controller->AllReduce(&mine, &lowest, 1, vtkCommunicator::MIN_OP);
  this->Controller->AllReduce(&mine, &highest, 1, vtkCommunicator::MAX_OP);
  if (lowest != highest)
  {
    return "the " + std::to_string(this->Controller->GetNumberOfProcesses()) +
      " processes have different inputs: each must have the whole volume, the same on all";
  }
  return std::string();
}

std::string vtkGlobalCubeVolumeAlgorithm::AgreeOnProblem(const std::string& problem) const
{
  if (!this->Controller || this->Controller->GetNumberOfProcesses() < 2)
  {
    return problem;
  }
  // Every process's problem, so that all report the first process's.
  const int count = this->Controller->GetNumberOfProcesses();
  vtkIdType length = static_cast<vtkIdType>(problem.size());
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(count));
  this->Controller->AllGather(&length, lengths.data(), 1);
  std::vector<vtkIdType> offsets(lengths.size(), 0);
  for (std::size_t n = 1; n < lengths.size(); ++n)
  {
    offsets[n] = offsets[n - 1] + lengths[n - 1];
  }
  std::vector<char> problems(static_cast<std::size_t>(offsets.back() + lengths.back()) + 1);
  this->Controller->AllGatherV(
    problem.data(), problems.data(), length, lengths.data(), offsets.data());
  for (int n = 0; n < count; ++n)
  {
    if (lengths[n] > 0)
    {
      return "process " + std::to_string(n) + " of " + std::to_string(count) + ": " +
        std::string(problems.data() + offsets[n], static_cast<std::size_t>(lengths[n]));
    }
  }
  return std::string();
}

int vtkGlobalCubeVolumeAlgorithm::CountProcessesOnThisHost() const
{
  if (!this->Controller || this->Controller->GetNumberOfProcesses() < 2)
  {
    return 1;
  }
  vtksys::SystemInformation system;
  const std::string host = system.GetHostname();
  const unsigned long mine = std::hash<std::string>()(host);
  std::vector<unsigned long> hosts(
    static_cast<std::size_t>(this->Controller->GetNumberOfProcesses()));
  this->Controller->AllGather(&mine, hosts.data(), 1);
  return static_cast<int>(std::count(hosts.begin(), hosts.end(), mine));
}

void vtkGlobalCubeVolumeAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpacityUnitDistance: " << this->OpacityUnitDistance << "\n";
  os << indent << "Albedo: " << this->Albedo << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
