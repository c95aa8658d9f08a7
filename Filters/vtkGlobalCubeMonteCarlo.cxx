// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeMonteCarlo.h"

#include "vtkGlobalCubeControllerDistribution.h"
#include "vtkGlobalCubeInputConversion.h"

#include "MonteCarlo.h"

#include <memory>

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkGlobalCubeMonteCarlo);

vtkGlobalCubeMonteCarlo::vtkGlobalCubeMonteCarlo() = default;
vtkGlobalCubeMonteCarlo::~vtkGlobalCubeMonteCarlo() = default;

std::string vtkGlobalCubeMonteCarlo::CheckProperties() const
{
  for (const std::string& problem :
    { RangeProblem("Histories", static_cast<double>(this->Histories), this->Histories >= 1, ">= 1"),
      RangeProblem("Batches", this->Batches, this->Batches >= 2 && this->Batches <= 100000,
        "between 2 and 100000"),
      this->Superclass::CheckProperties() })
  {
    if (!problem.empty())
    {
      return problem;
    }
  }
  return std::string();
}

int vtkGlobalCubeMonteCarlo::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  globalcube::Medium medium;
  vtkGlobalCubeInputLayout layout;
  if (!this->ReadMedium(inputVector, medium, layout))
  {
    return 0;
  }
  globalcube::MonteCarloSettings settings;
  settings.Histories = this->Histories;
  settings.Seed = this->Seed;
  settings.Batches = this->Batches;
  settings.NumberOfThreads = this->NumberOfThreads;
  const std::unique_ptr<vtkGlobalCubeControllerDistribution> processes = this->MakeDistribution();
  settings.Processes = processes.get();
  globalcube::MonteCarloResult result;
  const globalcube::MonteCarlo solver(medium, settings);
  if (!solver.Solve(result,
        [this](double fraction)
        {
          this->UpdateProgress(fraction);
          // GetAbortExecute, not CheckAbort: CheckAbort makes the executive clear the
          // output, and an
          // aborted run must keep the previous one.
          return !this->GetAbortExecute();
        }))
  {
    return 1;
  }

  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->ShallowCopy(vtkImageData::GetData(inputVector[0]));
  vtkDataSetAttributes* attributes = vtkGlobalCubeVoxelAttributes(output, layout);
  vtkGlobalCubeAddVoxelArray(
    attributes, "IncidentRadiation", result.IncidentRadiation, result.Channels);
  vtkGlobalCubeAddVoxelArray(
    attributes, "IncidentRadiationError", result.StandardError, result.Channels);
  const struct
  {
    const char* Name;
    const std::vector<double>& Values;
  } totals[] = { { "TotalEmittedPower", result.EmittedPower },
    { "TotalAbsorbedPower", result.AbsorbedPower }, { "TotalEscapedPower", result.EscapedPower },
    { "Seconds", { result.Seconds } },
    { "Processes", { processes ? static_cast<double>(processes->GetNumberOfProcesses()) : 1.0 } } };
  for (const auto& total : totals)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(total.Name);
    array->SetNumberOfComponents(static_cast<int>(total.Values.size()));
    array->InsertNextTuple(total.Values.data());
    output->GetFieldData()->AddArray(array);
  }
  KeepRequestedPiece(output, outputVector);
  return 1;
}

void vtkGlobalCubeMonteCarlo::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Histories: " << this->Histories << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Batches: " << this->Batches << "\n";
}
