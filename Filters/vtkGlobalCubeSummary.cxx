// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeSummary.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkSMPTools.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
void AddString(vtkFieldData* data, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->AddArray(array);
}

void AddNumbers(vtkFieldData* data, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.size()));
  array->SetNumberOfTuples(1);
  for (std::size_t c = 0; c < values.size(); ++c)
  {
    array->SetComponent(0, static_cast<int>(c), values[c]);
  }
  data->AddArray(array);
}
} // namespace

void vtkGlobalCubeSummary::SetFromResult(const globalcube::SolverResult& result)
{
  this->Iterations = result.Iterations;
  this->Converged = result.Converged;
  this->Residual = result.Residual;
  this->ErrorEstimate = result.ErrorEstimate;
  this->GatherChange = result.GatherChange;
  this->Seconds = result.Seconds;
  this->EmittedPower = result.EmittedPower;
  this->AbsorbedPower = result.AbsorbedPower;
  this->EscapedPower = result.EscapedPower;
  this->TransportCorrection = { result.SmallestTransportCorrection,
    result.LargestTransportCorrection };
  this->DirectLight = result.Direct;
  this->LeavesPerLevel.clear();
  for (const globalcube::HierarchyLevel& level : result.Hierarchy)
  {
    this->LeavesPerLevel.push_back(
      static_cast<double>(std::count(level.IsLeaf.begin(), level.IsLeaf.end(), std::uint8_t(1))));
  }
}

double vtkGlobalCubeSummary::EnergyBalanceError() const
{
  double worst = 0.0;
  for (std::size_t c = 0; c < this->EmittedPower.size(); ++c)
  {
    if (this->EmittedPower[c] > 0.0)
    {
      worst = std::max(worst,
        std::fabs(this->EmittedPower[c] - this->AbsorbedPower[c] - this->EscapedPower[c]) /
          this->EmittedPower[c]);
    }
  }
  return worst;
}

void vtkGlobalCubeSummary::AddToFieldData(vtkFieldData* data) const
{
  AddString(data, "Backend", this->Backend);
  if (!this->BackendChoice.empty())
  {
    AddString(data, "BackendChoice", this->BackendChoice);
  }
  AddString(data, "Device", this->Device);
  AddString(data, "Effects", this->Effects);
  AddString(data, "Accuracy", this->Accuracy);
  AddNumbers(data, "FrameBufferSize", { static_cast<double>(this->FrameBufferSize) });
  AddNumbers(data, "GatherLevels", { static_cast<double>(this->GatherLevels) });
  if (this->GatherLevels > 1)
  {
    AddNumbers(data, "GatherFootprint", { this->GatherFootprint });
  }
  AddNumbers(data, "ConvergenceTolerance", { this->ConvergenceTolerance });
  AddNumbers(data, "Processes", { static_cast<double>(this->Processes) });
  if (!this->LeavesPerLevel.empty())
  {
    AddNumbers(data, "HierarchyLevels", { static_cast<double>(this->LeavesPerLevel.size()) - 1.0 });
    AddNumbers(data, "LeavesPerLevel", this->LeavesPerLevel);
  }
  AddNumbers(data, "Iterations", { static_cast<double>(this->Iterations) });
  AddNumbers(data, "Converged", { this->Converged ? 1.0 : 0.0 });
  AddNumbers(data, "Residual", { this->Residual });
  AddNumbers(data, "ErrorEstimate", { this->ErrorEstimate });
  AddNumbers(data, "GatherChange", { this->GatherChange });
  AddNumbers(data, "Seconds", { this->Seconds });
  AddNumbers(data, "TotalEmittedPower", this->EmittedPower);
  AddNumbers(data, "TotalAbsorbedPower", this->AbsorbedPower);
  AddNumbers(data, "TotalEscapedPower", this->EscapedPower);
  AddNumbers(data, "EnergyBalanceError", { this->EnergyBalanceError() });
  if (!this->TransportCorrection.empty())
  {
    AddNumbers(data, "TransportCorrection", this->TransportCorrection);
  }
  if (this->DirectLight.Ran)
  {
    AddNumbers(data, "DirectLightEmitters", { static_cast<double>(this->DirectLight.Emitters) });
    AddNumbers(data, "DirectLightRaysPerReceiver", { this->DirectLight.RaysPerReceiver });
    AddNumbers(data, "DirectLightSeconds", { this->DirectLight.Seconds });
    AddNumbers(data, "DirectLightCorrection",
      { this->DirectLight.SmallestCorrection, this->DirectLight.LargestCorrection });
    if (this->DirectLight.Lobes > 0)
    {
      AddNumbers(data, "FirstScatteringLobes", { static_cast<double>(this->DirectLight.Lobes) });
      AddNumbers(data, "FirstScatteringLobeCorrection",
        { this->DirectLight.SmallestLobeCorrection, this->DirectLight.LargestLobeCorrection });
    }
  }
}

std::string vtkGlobalCubeSummary::DescribeCPU(int requestedThreads)
{
  std::ostringstream text;
  int threads = requestedThreads;
  if (threads <= 0)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config(0, "STDThread", false),
      [&threads]() { threads = vtkSMPTools::GetEstimatedNumberOfThreads(); });
  }
  text << "CPU, " << threads << " thread" << (threads == 1 ? "" : "s")
       << " (vtkSMPTools STDThread)";
  return text.str();
}

void vtkGlobalCubeSummary::FillConvergenceTable(
  vtkTable* table, const globalcube::SolverResult& result)
{
  std::vector<globalcube::RelaxationStep> steps = result.Setup;
  steps.insert(steps.end(), result.Steps.begin(), result.Steps.end());
  vtkNew<vtkIntArray> level;
  level->SetName("Level");
  vtkNew<vtkIntArray> step;
  step->SetName("Step");
  vtkNew<vtkDoubleArray> elements;
  elements->SetName("Elements");
  vtkNew<vtkDoubleArray> rays;
  rays->SetName("Rays");
  vtkNew<vtkDoubleArray> voxelSteps;
  voxelSteps->SetName("VoxelSteps");
  vtkNew<vtkDoubleArray> seconds;
  seconds->SetName("Seconds");
  vtkNew<vtkDoubleArray> maxUpdate;
  maxUpdate->SetName("MaxUpdate");
  vtkNew<vtkDoubleArray> errorEstimate;
  errorEstimate->SetName("ErrorEstimate");
  vtkNew<vtkDoubleArray> change;
  change->SetName("Change");
  vtkNew<vtkStringArray> kind;
  kind->SetName("Kind");
  vtkNew<vtkDoubleArray> exchangeSeconds;
  exchangeSeconds->SetName("ExchangeSeconds");
  vtkNew<vtkDoubleArray> exchangedBytes;
  exchangedBytes->SetName("ExchangedBytes");
  vtkNew<vtkDoubleArray> imbalance;
  imbalance->SetName("LoadImbalance");
  for (const globalcube::RelaxationStep& row : steps)
  {
    level->InsertNextValue(row.Level);
    step->InsertNextValue(row.Step);
    elements->InsertNextValue(static_cast<double>(row.Elements));
    rays->InsertNextValue(static_cast<double>(row.Rays));
    voxelSteps->InsertNextValue(row.VoxelSteps);
    seconds->InsertNextValue(row.Seconds);
    maxUpdate->InsertNextValue(row.MaxUpdate);
    errorEstimate->InsertNextValue(row.ErrorEstimate);
    change->InsertNextValue(row.Change);
    kind->InsertNextValue(globalcube::RelaxationStep::GetKindName(row.Type));
    exchangeSeconds->InsertNextValue(row.ExchangeSeconds);
    exchangedBytes->InsertNextValue(row.ExchangedBytes);
    imbalance->InsertNextValue(row.LoadImbalance);
  }
  for (vtkAbstractArray* column : std::initializer_list<vtkAbstractArray*>{
         level, step, elements, rays, voxelSteps, seconds, maxUpdate, errorEstimate, change, kind,
         exchangeSeconds, exchangedBytes, imbalance })
  {
    table->AddColumn(column);
  }
}
