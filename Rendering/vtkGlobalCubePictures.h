// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkGlobalCubePictures.h
 * The pictures of a radiosity result, added as renderers to a (headless) render window: a
 * colour-mapped slice with its legend, optionally with the hierarchy's leaf elements drawn over it
 * (the paper's Fig. 14), and the volume rendering of the RGB radiosity (Figs. 11 and 12). Used by
 * `globalcube picture` and the regression images.
 */
#ifndef vtkGlobalCubePictures_h
#define vtkGlobalCubePictures_h

#include "vtkGlobalCubeRenderingModule.h" // for export macro

#include <string> // for the array names and errors

class vtkImageData;
class vtkMultiBlockDataSet;
class vtkRenderWindow;

/**
 * The z slice @p slice of @p array of @p image (channel 0, a log colour scale over @p decades
 * below its maximum) on the left of @p window, its legend on the right; with @p hierarchy (the
 * filter's output port 1, may be null) the outline of every leaf element the slice crosses,
 * coloured by level. Returns false and sets @p error when the array, the slice or a value to show
 * is missing.
 */
VTKGLOBALCUBERENDERING_EXPORT bool vtkGlobalCubeAddSliceView(vtkRenderWindow* window, vtkImageData* image,
  const std::string& array, int slice, double decades, vtkMultiBlockDataSet* hierarchy,
  std::string& error);

/**
 * A volume rendering of @p image filling @p window: each voxel shows the colour of
 * @p colourArray (1 or 3 components, tone-mapped by 1 - exp(-exposure x value / p99), p99 the
 * 99th percentile of its values) and absorbs with the opacity per voxel of @p opacityArray, seen
 * from the front (-y) and above. Returns false and sets @p error when an array is missing.
 */
VTKGLOBALCUBERENDERING_EXPORT bool vtkGlobalCubeAddVolumeView(vtkRenderWindow* window, vtkImageData* image,
  const std::string& colourArray, const std::string& opacityArray, double exposure,
  std::string& error);

#endif
