// SPDX-License-Identifier: BSD-3-Clause
#include "VoxelMeans.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace globalcube
{
namespace
{
/// The voxel mean of every voxel-channel of a range from the centre values (read-only), with
/// the known part's shift and second differences where there is one (else empty).
class VoxelMeanFunctor
{
public:
  VoxelMeanFunctor(const Medium& medium, const std::vector<std::uint8_t>& computed,
    const std::vector<float>& centres, const std::vector<float>& knownShift,
    const std::vector<float>& knownSecond, std::vector<float>& means)
    : TheMedium(medium)
    , Computed(computed)
    , Centres(centres)
    , KnownShift(knownShift)
    , KnownSecond(knownSecond)
    , Means(means)
  {
  }

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    const std::array<int, 3>& n = this->TheMedium.GetExtent();
    const int channels = this->TheMedium.GetNumberOfChannels();
    const std::array<std::size_t, 3> stride = { 1, static_cast<std::size_t>(n[0]),
      static_cast<std::size_t>(n[0]) * n[1] };
    const bool known = !this->KnownShift.empty();
    for (vtkIdType value = begin; value < end; ++value)
    {
      const std::size_t voxel = static_cast<std::size_t>(value) / channels;
      const int c = static_cast<int>(value % channels);
      if (!this->Usable(voxel, c))
      {
        continue;
      }
      const std::array<int, 3> ijk = { static_cast<int>(voxel % n[0]),
        static_cast<int>((voxel / n[0]) % n[1]), static_cast<int>(voxel / stride[2]) };
      const double centre = this->Centres[value];
      double curvature = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        if (ijk[a] == 0 || ijk[a] == n[a] - 1)
        {
          continue;
        }
        const std::size_t lower = voxel - stride[a], upper = voxel + stride[a];
        if (this->Usable(lower, c) && this->Usable(upper, c))
        {
          curvature += static_cast<double>(this->Centres[lower * channels + c]) - 2.0 * centre +
            static_cast<double>(this->Centres[upper * channels + c]) -
            (known ? static_cast<double>(this->KnownSecond[3 * value + a]) : 0.0);
        }
      }
      const double shift = known ? static_cast<double>(this->KnownShift[value]) : 0.0;
      // (Without a known part the mean is at least 3/4 of G; with one only rounding can make it
      // negative.)
      this->Means[value] = static_cast<float>(std::max(0.0, centre + curvature / 24.0 + shift));
    }
  }

private:
  /// Translucent in channel @p c, not empty, and with a computed G.
  bool Usable(std::size_t voxel, int c) const
  {
    return (this->Computed.empty() || this->Computed[voxel]) &&
      std::isfinite(
        this->TheMedium.Extinction[voxel * this->TheMedium.GetNumberOfChannels() + c]) &&
      !this->TheMedium.IsEmpty(voxel);
  }

  const Medium& TheMedium;
  const std::vector<std::uint8_t>& Computed;
  const std::vector<float>& Centres;
  const std::vector<float>& KnownShift;
  const std::vector<float>& KnownSecond;
  std::vector<float>& Means;
};
} // namespace

void CentresToVoxelMeans(const Medium& medium, const std::vector<std::uint8_t>& computed,
  std::vector<float>& incidentRadiation)
{
  CentresToVoxelMeans(medium, computed, incidentRadiation, {}, {});
}

void CentresToVoxelMeans(const Medium& medium, const std::vector<std::uint8_t>& computed,
  std::vector<float>& incidentRadiation, const std::vector<float>& meanShift,
  const std::vector<float>& secondDifferences)
{
  const std::vector<float> centres = incidentRadiation;
  VoxelMeanFunctor functor(
    medium, computed, centres, meanShift, secondDifferences, incidentRadiation);
  vtkSMPTools::For(0, static_cast<vtkIdType>(centres.size()), functor);
}

} // namespace globalcube
