// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SceneLibrary.h
 * Procedural test scenes: the reference problems of Testing/Data/Reference and the scenes that
 * exercise the hard parts of the method (a one-voxel opaque wall, an opaque block in haze). A scene
 * is given as the filter's input arrays -- Source, Opacity (per OpacityUnitDistance = the voxel
 * spacing), Albedo -- on a grid of voxel centres.
 */
#ifndef globalcube_SceneLibrary_h
#define globalcube_SceneLibrary_h

#include "Medium.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace globalcube
{

struct SceneArrays
{
  std::array<int, 3> Extent = { 0, 0, 0 };     ///< voxels per axis
  std::array<double, 3> Spacing = { 1, 1, 1 }; ///< voxel size
  std::array<double, 3> Origin = { 0, 0, 0 };  ///< centre of voxel (0, 0, 0)
  int Channels = 1;
  /// Per voxel and channel (voxel-major), as the filter takes them.
  std::vector<float> Source;
  std::vector<float> Opacity;
  std::vector<float> Albedo;
  std::vector<float> Anisotropy; ///< Henyey-Greenstein g; empty for isotropic scenes
};

/// The medium a scene describes, reading Opacity per voxel (OpacityUnitDistance = mean spacing).
Medium ToMedium(const SceneArrays& scene);

class SceneLibrary
{
public:
  /// Names of the scenes, with one line of description each.
  static const std::map<std::string, std::string>& GetDescriptions();
  /// Numeric parameters a scene reads (name -> default).
  static std::map<std::string, double> GetDefaultParameters(const std::string& name);
  /// Default grid size of a scene.
  static int GetDefaultSize(const std::string& name);

  /**
   * Build scene @p name on a @p size^3 grid (size 0: the scene's default) with @p parameters
   * overriding the defaults. Throws std::invalid_argument for an unknown name or parameter.
   */
  static SceneArrays Make(const std::string& name, int size,
    const std::map<std::string, double>& parameters = std::map<std::string, double>());
};

} // namespace globalcube

#endif
