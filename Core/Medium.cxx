// SPDX-License-Identifier: BSD-3-Clause
#include "Medium.h"

#include <cmath>
#include <sstream>

namespace globalcube
{

Medium::Medium(const std::array<int, 3>& extent, const std::array<double, 3>& spacing, int channels)
  : Extent(extent)
  , Spacing(spacing)
  , Channels(channels)
{
  const std::size_t values = this->GetNumberOfVoxels() * channels;
  this->Extinction.assign(values, 0.0f);
  this->Albedo.assign(values, 0.0f);
  this->Emission.assign(values, 0.0f);
  this->Anisotropy.assign(values, 0.0f);
}

float Medium::ExtinctionFromOpacity(double alpha, double unitDistance)
{
  if (alpha >= 1.0)
  {
    return INFINITY;
  }
  return static_cast<float>(-std::log1p(-alpha) / unitDistance);
}

std::string Medium::Validate() const
{
  const std::size_t voxels = this->GetNumberOfVoxels();
  auto describe = [this](std::size_t v)
  {
    std::ostringstream where;
    const std::size_t i = v % this->Extent[0];
    const std::size_t j = (v / this->Extent[0]) % this->Extent[1];
    const std::size_t k = v / (static_cast<std::size_t>(this->Extent[0]) * this->Extent[1]);
    where << "voxel " << v << " (i, j, k) = (" << i << ", " << j << ", " << k << ")";
    return where.str();
  };
  for (std::size_t v = 0; v < voxels; ++v)
  {
    for (int c = 0; c < this->Channels; ++c)
    {
      const std::size_t n = v * this->Channels + c;
      std::ostringstream error;
      if (!(this->Emission[n] >= 0.0f && this->Emission[n] <= MaximumSource))
      {
        error << "emission " << this->Emission[n] << " at " << describe(v) << ", channel " << c
              << " is not in [0, 1e30]";
      }
      else if (std::isnan(this->Extinction[n]) || this->Extinction[n] < 0.0f)
      {
        error << "extinction " << this->Extinction[n] << " at " << describe(v) << ", channel " << c
              << " is not >= 0";
      }
      else if (!(this->Albedo[n] >= 0.0f && this->Albedo[n] <= 1.0f))
      {
        error << "albedo " << this->Albedo[n] << " at " << describe(v) << ", channel " << c
              << " is outside [0, 1]";
      }
      else if (!(this->Anisotropy[n] > -1.0f && this->Anisotropy[n] < 1.0f))
      {
        error << "anisotropy " << this->Anisotropy[n] << " at " << describe(v) << ", channel " << c
              << " is outside (-1, 1)";
      }
      else if (std::isinf(this->Extinction[n]) && this->Albedo[n] == 1.0f &&
        this->Emission[n] > 0.0f)
      {
        error << "an opaque voxel with albedo 1 and emission " << this->Emission[n] << " at "
              << describe(v) << ", channel " << c
              << " has no equilibrium (its light can neither escape nor be absorbed)";
      }
      if (!error.str().empty())
      {
        return error.str();
      }
    }
  }
  return std::string();
}

} // namespace globalcube
