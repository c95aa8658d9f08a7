// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubePluginDefaults.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionManager.h"
#include "vtkSMTransferFunctionProxy.h"

#include <cmath>
#include <cstring>

namespace
{
/// Decades of light below the brightest voxel that a new colour map of it spans.
constexpr double ShownDecades = 4.0;

/// A representation proxy being registered: colour a Slice of the filter's port 0 by its light.
void ColourByLight(vtkObject*, unsigned long, void*, void* callData)
{
  const auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(callData);
  if (!info || info->Type != vtkSMProxyManager::RegisteredProxyInformation::PROXY ||
    !info->GroupName || std::strcmp(info->GroupName, "representations") != 0)
  {
    return;
  }
  vtkSMProxy* representation = info->Proxy;
  if (!representation->GetProperty("Input") || !representation->GetProperty("ColorArrayName") ||
    !representation->GetProperty("Representation"))
  {
    return;
  }
  vtkSMPropertyHelper input(representation, "Input");
  vtkSMProxy* producer = input.GetAsProxy();
  if (!producer || !producer->GetXMLName() ||
    std::strcmp(producer->GetXMLName(), "GlobalCubeRadiosity") != 0 || input.GetOutputPort() != 0)
  {
    return;
  }
  const char* type = vtkSMPropertyHelper(representation, "Representation").GetAsString();
  const char* colour =
    vtkSMPropertyHelper(representation, "ColorArrayName").GetInputArrayNameToProcess();
  const bool light = colour &&
    (std::strcmp(colour, "IncidentRadiation") == 0 || std::strcmp(colour, "Radiosity") == 0);
  if (!type || std::strcmp(type, "Slice") != 0 || light)
  {
    return; // a representation the user or a state file has chosen
  }
  vtkSMSessionProxyManager* proxies = representation->GetSessionProxyManager();
  const bool newColourMap = !proxies->GetProxy("lookup_tables", "IncidentRadiation.PVLookupTable");
  for (int association : { vtkDataObject::POINT, vtkDataObject::CELL })
  {
    vtkPVArrayInformation* array =
      vtkSMSourceProxy::SafeDownCast(producer)->GetDataInformation(0)->GetArrayInformation(
        "IncidentRadiation", association);
    if (!array ||
      !vtkSMPVRepresentationProxy::SetScalarColoring(
        representation, "IncidentRadiation", association))
    {
      continue;
    }
    vtkSMProxy* colourMap = vtkSMPropertyHelper(representation, "LookupTable").GetAsProxy();
    if (colourMap && newColourMap)
    {
      // Log-scaled over the decades below the brightest voxel: the lamp and what it lights.
      const double brightest = array->GetComponentFiniteRange(-1)[1];
      if (brightest > 0.0)
      {
        // The range first: a log scale refuses the new map's [0, 1]. It stays (no automatic
        // rescale): the data's range starts at the dark voxels' 0, which a log scale cannot show.
        vtkSMTransferFunctionProxy::RescaleTransferFunction(
          colourMap, brightest * std::pow(10.0, -ShownDecades), brightest);
        vtkSMPropertyHelper(colourMap, "UseLogScale").Set(1);
        vtkSMPropertyHelper(colourMap, "AutomaticRescaleRangeMode")
          .Set(vtkSMTransferFunctionManager::NEVER);
        colourMap->UpdateVTKObjects();
      }
    }
    representation->UpdateVTKObjects();
    return;
  }
}
} // namespace

void vtkGlobalCubeRegisterPluginDefaults()
{
  static bool registered = false;
  if (registered || !vtkSMProxyManager::IsInitialized())
  {
    return;
  }
  registered = true;
  // The proxy manager forwards the registrations of every session.
  vtkNew<vtkCallbackCommand> colourByLight;
  colourByLight->SetCallback(ColourByLight);
  vtkSMProxyManager::GetProxyManager()->AddObserver(vtkCommand::RegisterEvent, colourByLight);
}
