// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FaceSlots.h
 * Where the light entering each receiving face of a receiver comes from along one pixel (the
 * positional correction, docs/method.md §4): the face the pixel's ray leaves by sees the ray; in
 * an optically thick receiver another face facing the pixel sees its neighbour's ray, or vacuum at
 * the grid's boundary. The CPU sweep shades the slots this way, the transport balance
 * (TransportBalance.h) and the lobes' counting pass (FirstScattering.h) walk the same slots
 * backwards; ProjectionFS.glsl mirrors it.
 */
#ifndef globalcube_FaceSlots_h
#define globalcube_FaceSlots_h

#include "CubeTables.h"
#include "Medium.h"
#include "SweepOperator.h"

#include <algorithm>
#include <array>
#include <cstddef>

namespace globalcube
{

/// The light slot a (the receiving face across axis a) of a pixel gathers.
enum class SlotLight
{
  CentreRay, ///< the pixel's own ray
  Vacuum,    ///< nothing: the face is on the grid's boundary
  Neighbour  ///< the neighbour's ray through the neighbour's half chord
};

/// Which channels of a voxel are optically thick enough for its faces to be shaded separately.
template <int Channels>
struct ThickChannels
{
  bool Channel[Channels];
  bool Any;
};

/// The thick channels of voxel @p p (all of them with @p shadeAllFaces, CellModelOptions).
template <int Channels>
ThickChannels<Channels> ThickChannelsOf(const Medium& medium, std::size_t p, bool shadeAllFaces)
{
  const std::array<double, 3>& h = medium.GetSpacing();
  const float thinSize = static_cast<float>(std::min(h[0], std::min(h[1], h[2])));
  ThickChannels<Channels> thick{};
  for (int c = 0; c < Channels; ++c)
  {
    thick.Channel[c] =
      shadeAllFaces || medium.Extinction[p * Channels + c] * thinSize >= ThickOpticalSize;
    thick.Any = thick.Any || thick.Channel[c];
  }
  return thick;
}

/**
 * The light of slot @p a of @p pixel for a receiver at @p ijk that has a thick channel
 * (@p thickReceiver). A thin voxel collides light in its volume, where the centre ray is the
 * right sample (the model weights the faces by 1 - P_u, which vanishes there).
 */
inline SlotLight SlotLightOf(const CubePixel& pixel, int a, bool thickReceiver,
  const std::array<int, 3>& ijk, const std::array<int, 3>& extent)
{
  if (!thickReceiver || (pixel.ExitMask & (1u << a)) || pixel.FaceShare[a] == 0.0)
  {
    return SlotLight::CentreRay;
  }
  const int neighbour = ijk[a] + (pixel.Direction[a] > 0.0 ? 1 : -1);
  return neighbour < 0 || neighbour >= extent[a] ? SlotLight::Vacuum : SlotLight::Neighbour;
}

/**
 * A backward walk of @p pixel's slots (the transport balance, the lobes' counting pass), for a
 * receiver whose collided power weights the pixel by @p weight per channel: the light of each
 * slot (@p light, SlotLightOf), and the weight per channel of the pixel's centre ray
 * (@p onRay). The model spreads the part P_u (@p uniformEscape) of each face's share over the
 * pixel's centre ray, and the rest where the face sees it: the centre ray, or in a thin channel
 * the centre ray in place of its neighbour's.
 */
template <int Channels>
void BackwardSlots(const CubePixel& pixel, const ThickChannels<Channels>& thick,
  const std::array<int, 3>& ijk, const std::array<int, 3>& extent, const double* weight,
  const double* uniformEscape, SlotLight* light, double* onRay)
{
  for (int c = 0; c < Channels; ++c)
  {
    onRay[c] = 0.0;
  }
  for (int a = 0; a < 3; ++a)
  {
    light[a] = SlotLightOf(pixel, a, thick.Any, ijk, extent);
    for (int c = 0; c < Channels; ++c)
    {
      const bool seesRay =
        light[a] == SlotLight::CentreRay || (light[a] == SlotLight::Neighbour && !thick.Channel[c]);
      onRay[c] += weight[c] * pixel.FaceShare[a] *
        (uniformEscape[c] + (seesRay ? 1.0 - uniformEscape[c] : 0.0));
    }
  }
}

/// The voxel across axis @p a from @p ijk in the direction of @p pixel.
inline std::array<int, 3> NeighbourAlong(
  const CubePixel& pixel, int a, const std::array<int, 3>& ijk)
{
  std::array<int, 3> neighbour = ijk;
  neighbour[a] += pixel.Direction[a] > 0.0 ? 1 : -1;
  return neighbour;
}

} // namespace globalcube

#endif
