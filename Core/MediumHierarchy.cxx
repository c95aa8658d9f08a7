// SPDX-License-Identifier: BSD-3-Clause
#include "MediumHierarchy.h"

#include "HaarPyramid.h"

#include <algorithm>
#include <cmath>

namespace globalcube
{
namespace
{
/// The largest magnitude over detail types and channels of each cell of a level.
std::vector<float> LargestDetail(const HaarPyramid& pyramid, int level, double scale)
{
  const std::vector<float>& details = pyramid.GetDetails(level);
  const std::size_t perCell = HaarPyramid::DetailTypes * pyramid.GetNumberOfChannels();
  std::vector<float> largest(details.size() / perCell, 0.0f);
  for (std::size_t cell = 0; cell < largest.size(); ++cell)
  {
    float value = 0.0f;
    for (std::size_t n = 0; n < perCell; ++n)
    {
      value = std::max(value, std::fabs(details[cell * perCell + n]));
    }
    largest[cell] = static_cast<float>(value * scale);
  }
  return largest;
}

/// The measure of level m includes the finer levels' inside each cell.
void IncludeFinerLevels(std::vector<std::vector<float>>& measure,
  const std::vector<std::array<int, 3>>& extents)
{
  for (std::size_t m = 2; m < measure.size(); ++m)
  {
    const std::array<int, 3>& fine = extents[m - 1];
    const std::array<int, 3>& coarse = extents[m];
    for (int k = 0; k < fine[2]; ++k)
    {
      for (int j = 0; j < fine[1]; ++j)
      {
        for (int i = 0; i < fine[0]; ++i)
        {
          const std::size_t child = (static_cast<std::size_t>(k) * fine[1] + j) * fine[0] + i;
          const std::size_t parent =
            (static_cast<std::size_t>(k / 2) * coarse[1] + j / 2) * coarse[0] + i / 2;
          measure[m][parent] = std::max(measure[m][parent], measure[m - 1][child]);
        }
      }
    }
  }
}
} // namespace

MediumHierarchy::MediumHierarchy(const Medium& fine, int levels)
{
  const int channels = fine.GetNumberOfChannels();
  const std::array<int, 3>& extent = fine.GetExtent();
  const std::array<double, 3>& h = fine.GetSpacing();
  const double edge = std::min({ h[0], h[1], h[2] });
  const std::size_t values = fine.GetNumberOfVoxels() * channels;

  std::vector<float> alpha(values), alphaEmission(values), alphaAlbedo(values),
    alphaAlbedoAnisotropy(values);
  for (std::size_t n = 0; n < values; ++n)
  {
    const double a = -std::expm1(-static_cast<double>(fine.Extinction[n]) * edge);
    alpha[n] = static_cast<float>(a);
    alphaEmission[n] = static_cast<float>(a * fine.Emission[n]);
    alphaAlbedo[n] = static_cast<float>(a * fine.Albedo[n]);
    alphaAlbedoAnisotropy[n] = static_cast<float>(a * fine.Albedo[n] * fine.Anisotropy[n]);
  }
  const HaarPyramid opacity(alpha, extent, channels, levels);
  const HaarPyramid emission(fine.Emission, extent, channels, levels);
  const HaarPyramid shownEmission(alphaEmission, extent, channels, levels);
  const HaarPyramid collidedAlbedo(alphaAlbedo, extent, channels, levels);
  const HaarPyramid scatteredAnisotropy(alphaAlbedoAnisotropy, extent, channels, levels);

  const float largestEmission =
    fine.Emission.empty() ? 0.0f : *std::max_element(fine.Emission.begin(), fine.Emission.end());
  const double emissionScale = largestEmission > 0.0f ? 1.0 / largestEmission : 0.0;

  std::vector<std::array<int, 3>> extents;
  this->Media.push_back(fine);
  this->OpacityDetail.emplace_back(fine.GetNumberOfVoxels(), 0.0f);
  this->EmissionDetail.emplace_back(fine.GetNumberOfVoxels(), 0.0f);
  extents.push_back(extent);
  for (int m = 1; m <= levels; ++m)
  {
    const std::array<int, 3>& cells = opacity.GetExtent(m);
    extents.push_back(cells);
    const std::array<double, 3> spacing = { h[0] * extent[0] / cells[0],
      h[1] * extent[1] / cells[1], h[2] * extent[2] / cells[2] };
    Medium coarse(cells, spacing, channels);
    const std::vector<float>& a = opacity.GetLowpass(m);
    const std::vector<float>& ae = shownEmission.GetLowpass(m);
    const std::vector<float>& aa = collidedAlbedo.GetLowpass(m);
    const std::vector<float>& aag = scatteredAnisotropy.GetLowpass(m);
    const std::vector<float>& e = emission.GetLowpass(m);
    for (std::size_t n = 0; n < a.size(); ++n)
    {
      // Opacity per fine voxel edge, the same per unit length as the voxels it averages. At most
      // the largest float opacity below 1: an average is never exactly opaque, so it cannot make
      // an opaque, conservative, emitting cell (which has no equilibrium) out of thick voxels.
      const double mean = std::min(1.0 - 0x1p-24, static_cast<double>(a[n]));
      coarse.Extinction[n] = static_cast<float>(-std::log1p(-mean) / edge);
      if (a[n] > 0.0f)
      {
        coarse.Emission[n] = ae[n] / a[n];
        coarse.Albedo[n] = std::min(1.0f, aa[n] / a[n]);
        coarse.Anisotropy[n] = aa[n] > 0.0f ? aag[n] / aa[n] : 0.0f;
      }
      else
      {
        coarse.Emission[n] = e[n]; // a transparent cell emits nothing whatever e is
      }
    }
    this->Media.push_back(std::move(coarse));
    this->OpacityDetail.push_back(LargestDetail(opacity, m, 1.0));
    this->EmissionDetail.push_back(LargestDetail(emission, m, emissionScale));
  }
  IncludeFinerLevels(this->OpacityDetail, extents);
  IncludeFinerLevels(this->EmissionDetail, extents);
}

} // namespace globalcube
