// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Medium.h
 * The participating medium on a voxel grid: the input of the solvers.
 *
 * Every voxel is a box of constant properties (the Haar scaling functions of the paper, eq. 25):
 * extinction sigma_t (may be +infinity: an exactly opaque voxel), single-scattering albedo a,
 * emitted radiance e (the Source: an opaque, non-scattering voxel with Source e shows radiance e),
 * and the Henyey-Greenstein asymmetry g of its scattering (0: isotropic).
 * All are per channel; a medium has one (gray) or three (RGB) channels.
 */
#ifndef globalcube_Medium_h
#define globalcube_Medium_h

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace globalcube
{

class Medium
{
public:
  Medium() = default;
  /// A medium of @p extent voxels of size @p spacing with @p channels channels, all zero.
  Medium(const std::array<int, 3>& extent, const std::array<double, 3>& spacing, int channels);

  const std::array<int, 3>& GetExtent() const { return this->Extent; }
  const std::array<double, 3>& GetSpacing() const { return this->Spacing; }
  int GetNumberOfChannels() const { return this->Channels; }
  std::size_t GetNumberOfVoxels() const
  {
    return static_cast<std::size_t>(this->Extent[0]) * this->Extent[1] * this->Extent[2];
  }
  double GetVoxelVolume() const { return this->Spacing[0] * this->Spacing[1] * this->Spacing[2]; }
  /// The linear index of voxel (@p i, @p j, @p k): i fastest.
  std::size_t Index(int i, int j, int k) const
  {
    return (static_cast<std::size_t>(k) * this->Extent[1] + j) * this->Extent[0] + i;
  }
  /// The voxel (i, j, k) of linear index @p voxel (the inverse of Index).
  std::array<int, 3> Coordinates(std::size_t voxel) const
  {
    const std::size_t row = voxel / static_cast<std::size_t>(this->Extent[0]);
    return { static_cast<int>(voxel % static_cast<std::size_t>(this->Extent[0])),
      static_cast<int>(row % static_cast<std::size_t>(this->Extent[1])),
      static_cast<int>(row / static_cast<std::size_t>(this->Extent[1])) };
  }

  /// Per voxel and channel, voxel-major: value[voxel * channels + channel].
  std::vector<float> Extinction;
  std::vector<float> Albedo;
  std::vector<float> Emission;
  std::vector<float> Anisotropy;

  /// The largest Source: the outputs are single precision, and G sums many times the Source.
  static constexpr double MaximumSource = 1e30;

  /// Whether @p voxel is empty: sigma_t = 0 in every channel (nothing there absorbs or scatters).
  bool IsEmpty(std::size_t voxel) const
  {
    for (int c = 0; c < this->Channels; ++c)
    {
      if (this->Extinction[voxel * this->Channels + c] > 0.0f)
      {
        return false;
      }
    }
    return true;
  }

  /// Extinction from an opacity alpha over @p unitDistance: sigma_t = -ln(1 - alpha) / d.
  static float ExtinctionFromOpacity(double alpha, double unitDistance);

  /**
   * Check the physical ranges (e in [0, MaximumSource], sigma_t >= 0, a in [0, 1], g in (-1, 1))
   * and the one configuration without an equilibrium (an opaque, conservative, emitting voxel).
   * Returns an empty string when the medium is valid, else one sentence naming the quantity, the
   * value and the first bad voxel.
   */
  std::string Validate() const;

private:
  std::array<int, 3> Extent = { 0, 0, 0 };
  std::array<double, 3> Spacing = { 1.0, 1.0, 1.0 };
  int Channels = 1;
};

} // namespace globalcube

#endif
