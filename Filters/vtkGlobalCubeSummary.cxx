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
  this->Seconds = result.Seconds;
  this->EmittedPower = result.EmittedPower;
  this->AbsorbedPower = result.AbsorbedPower;
  this->EscapedPower = result.EscapedPower;
  this->LeavesPerLevel.clear();
  for (const globalcube::HierarchyLevel& level : result.Hierarchy)
  {
    this->LeavesPerLevel.push_back(static_cast<double>(
      std::count(level.IsLeaf.begin(), level.IsLeaf.end(), std::uint8_t(1))));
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
  AddNumbers(data, "FrameBufferSize", { static_cast<double>(this->FrameBufferSize) });
  if (!this->LeavesPerLevel.empty())
  {
    AddNumbers(
      data, "HierarchyLevels", { static_cast<double>(this->LeavesPerLevel.size()) - 1.0 });
    AddNumbers(data, "LeavesPerLevel", this->LeavesPerLevel);
  }
  AddNumbers(data, "Iterations", { static_cast<double>(this->Iterations) });
  AddNumbers(data, "Converged", { this->Converged ? 1.0 : 0.0 });
  AddNumbers(data, "Residual", { this->Residual });
  AddNumbers(data, "Seconds", { this->Seconds });
  AddNumbers(data, "TotalEmittedPower", this->EmittedPower);
  AddNumbers(data, "TotalAbsorbedPower", this->AbsorbedPower);
  AddNumbers(data, "TotalEscapedPower", this->EscapedPower);
  AddNumbers(data, "EnergyBalanceError", { this->EnergyBalanceError() });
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

std::string vtkGlobalCubeSummary::DescribeEffects(
  const globalcube::Medium& medium, const globalcube::SolverResult& result)
{
  const std::array<double, 3>& h = medium.GetSpacing();
  const double size = (h[0] + h[1] + h[2]) / 3.0;
  double maximumAlbedo = 0.0;
  double smallestG = 0.0;
  double largestG = 0.0;
  std::size_t thick = 0;
  std::size_t opaque = 0;
  for (std::size_t n = 0; n < medium.Extinction.size(); ++n)
  {
    maximumAlbedo = std::max<double>(maximumAlbedo, medium.Albedo[n]);
    smallestG = std::min<double>(smallestG, medium.Anisotropy[n]);
    largestG = std::max<double>(largestG, medium.Anisotropy[n]);
    opaque += std::isinf(medium.Extinction[n]) ? 1 : 0;
    thick += medium.Extinction[n] * size > 1.0 ? 1 : 0;
  }
  std::ostringstream text;
  text << (medium.GetNumberOfChannels() == 3 ? "RGB (3 channels)" : "gray (1 channel)") << "; ";
  if (maximumAlbedo > 0.0)
  {
    if (smallestG != 0.0 || largestG != 0.0)
    {
      text << "Henyey-Greenstein scattering (g from " << smallestG << " to " << largestG << ")";
    }
    else
    {
      text << "isotropic scattering";
    }
    text << " (largest albedo " << maximumAlbedo
         << "): "
         << (result.Preconditioned
                ? "GMRES relaxation preconditioned by diffusion synthetic acceleration"
                : (result.Accelerated ? "GMRES relaxation" : "Jacobi relaxation"));
  }
  else
  {
    text << "no scattering: one transport pass";
  }
  text << "; six per-face values per voxel (" << thick << " optically thick, " << opaque
       << " opaque of " << medium.Extinction.size() << " voxel-channels)";
  return text.str();
}

void vtkGlobalCubeSummary::FillConvergenceTable(
  vtkTable* table, const std::vector<globalcube::RelaxationStep>& steps)
{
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
  for (const globalcube::RelaxationStep& row : steps)
  {
    level->InsertNextValue(row.Level);
    step->InsertNextValue(row.Step);
    elements->InsertNextValue(static_cast<double>(row.Elements));
    rays->InsertNextValue(static_cast<double>(row.Rays));
    voxelSteps->InsertNextValue(row.VoxelSteps);
    seconds->InsertNextValue(row.Seconds);
    maxUpdate->InsertNextValue(row.MaxUpdate);
  }
  for (vtkAbstractArray* column : std::initializer_list<vtkAbstractArray*>{
         level, step, elements, rays, voxelSteps, seconds, maxUpdate })
  {
    table->AddColumn(column);
  }
}
