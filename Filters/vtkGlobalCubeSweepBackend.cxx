// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeSweepBackend.h"

#include "vtkObjectFactory.h"

vtkAbstractObjectFactoryNewMacro(vtkGlobalCubeSweepBackend);

vtkGlobalCubeSweepBackend::vtkGlobalCubeSweepBackend() = default;

vtkGlobalCubeSweepBackend::~vtkGlobalCubeSweepBackend() = default;

globalcube::SweepOperatorFactory vtkGlobalCubeSweepBackend::GetSweepFactory()
{
  return [this](const globalcube::SweepContext& context) { return this->CreateSweep(context); };
}

void vtkGlobalCubeSweepBackend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  constexpr const char* devices[] = { "Auto", "Software", "GPU" };
  os << indent << "Device: " << devices[this->Device] << "\n";
  os << indent << "DeviceDescription: " << this->GetDeviceDescription() << "\n";
}
