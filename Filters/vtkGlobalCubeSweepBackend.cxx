// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeSweepBackend.h"

#include "vtkObjectFactory.h"

vtkAbstractObjectFactoryNewMacro(vtkGlobalCubeSweepBackend);

static_assert(
  vtkGlobalCubeSweepBackend::AUTO_DEVICE == static_cast<int>(globalcube::Device::Auto) &&
    vtkGlobalCubeSweepBackend::SOFTWARE == static_cast<int>(globalcube::Device::Software) &&
    vtkGlobalCubeSweepBackend::GPU == static_cast<int>(globalcube::Device::GPU),
  "DeviceType is not globalcube::Device");

vtkGlobalCubeSweepBackend::vtkGlobalCubeSweepBackend() = default;

vtkGlobalCubeSweepBackend::~vtkGlobalCubeSweepBackend() = default;

globalcube::SweepOperatorFactory vtkGlobalCubeSweepBackend::GetSweepFactory()
{
  return [this](const globalcube::SweepContext& context) { return this->CreateSweep(context); };
}

void vtkGlobalCubeSweepBackend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Device: " << globalcube::GetChoiceName<globalcube::Device>(this->Device) << "\n";
  os << indent << "DeviceDescription: " << this->GetDeviceDescription() << "\n";
}
