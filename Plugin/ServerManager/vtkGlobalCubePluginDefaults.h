// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkGlobalCubePluginDefaults.h
 * What ParaView shows of the filter's results by default, set up when the plugin loads (its
 * INITIALIZERS), in the GUI and in pvpython alike: a new Slice representation of the filter's
 * Radiosity port (the XML's RepresentationType hint) is coloured by IncidentRadiation, not by the
 * first array ParaView would pick (the server-manager XML has no hint for the colour array), on a
 * new colour map that is log-scaled over the decades below the brightest voxel (light spans
 * decades: a lamp and what it lights) and kept there (the data range includes the dark voxels' 0,
 * which a log scale cannot show). A representation or colour map the user or a state file
 * has set up is left as it is. (ParaView 5.11 does not apply array-specific colour-map settings,
 * so the colour map is set up here.)
 */
#ifndef vtkGlobalCubePluginDefaults_h
#define vtkGlobalCubePluginDefaults_h

#include "vtkGlobalCubeServerManagerModule.h" // For export macro

/// Register the plugin's display defaults (once per process; nothing where there is no proxy
/// manager, as on a server process).
VTKGLOBALCUBESERVERMANAGER_EXPORT void vtkGlobalCubeRegisterPluginDefaults();

#endif
