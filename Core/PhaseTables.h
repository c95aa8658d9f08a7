// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PhaseTables.h
 * The scattering correction of the global cube (paper eq. 31) for Henyey-Greenstein phase
 * functions: for light arriving along pixel k, how much of what a thin voxel scatters leaves
 * through each of its faces, relative to isotropic scattering (which is 1 everywhere).
 */
#ifndef globalcube_PhaseTables_h
#define globalcube_PhaseTables_h

#include "CubeTables.h"

#include <array>
#include <map>
#include <vector>

namespace globalcube
{

class PhaseTables
{
public:
  /// Asymmetry levels are tabulated this far apart and interpolated linearly in between.
  static constexpr double LevelSpacing = 0.05;

  explicit PhaseTables(const CubeTables& tables);

  /// Build the levels the asymmetries in @p anisotropy need (call before Lookup; not thread-safe).
  void Prepare(const std::vector<float>& anisotropy);

  /**
   * Relative face weights for asymmetry @p g and pixel @p k: 4 pi times the phase function, for
   * light arriving along the pixel, averaged over the directions leaving through each face (by
   * their projected area). Exact at the tabulated levels (multiples of LevelSpacing), linear in g
   * between them. All 1 for g = 0.
   */
  std::array<double, FaceCount> Lookup(double g, int k) const;

  /**
   * The face weights of level @p index (asymmetry index x LevelSpacing) for every pixel,
   * [k * FaceCount + f]: the table Lookup interpolates (all 1 for index 0). Built here when
   * Prepare did not need it.
   */
  std::vector<double> GetLevel(int index) const;

  /// The Henyey-Greenstein phase function (per steradian) at scattering cosine mu.
  static double HenyeyGreenstein(double g, double mu);

private:
  std::vector<double> BuildLevel(double g) const;

  const CubeTables& Tables;
  std::map<int, std::vector<double>> Levels; ///< level index -> [k * FaceCount + f]
};

} // namespace globalcube

#endif
