// SPDX-License-Identifier: BSD-3-Clause
#include "PhaseTables.h"

#include <algorithm>
#include <cmath>

namespace globalcube
{
namespace
{
/// The outgoing directions are integrated on a cube of at most this resolution: the face averages
/// are smooth in the incoming direction, and this keeps the tables' cost at 6 R^2 x 1536.
constexpr int OutgoingResolution = 16;
/// The most forward- or backward-peaked level tabulated: the top level (index 1 / LevelSpacing,
/// g = 1) would be a delta, which no table resolves; asymmetries beyond 0.95 interpolate towards
/// this one.
constexpr double LargestAsymmetry = 0.99;

double LevelAsymmetry(int index)
{
  return std::clamp(index * PhaseTables::LevelSpacing, -LargestAsymmetry, LargestAsymmetry);
}
} // namespace

PhaseTables::PhaseTables(const CubeTables& tables)
  : Tables(tables)
{
}

double PhaseTables::HenyeyGreenstein(double g, double mu)
{
  const double denominator = 1.0 + g * g - 2.0 * g * mu;
  return (1.0 - g * g) / (4.0 * M_PI * denominator * std::sqrt(denominator));
}

std::vector<double> PhaseTables::BuildLevel(double g) const
{
  // Outgoing directions leave a voxel through the faces facing them, by projected area: the
  // FaceShare of a cube of pixels for the same voxel shape.
  const CubeTables outgoing(std::min(OutgoingResolution, this->Tables.GetResolution()),
    this->Tables.GetSpacing(), { 1, 1, 1 });
  const std::vector<CubePixel>& out = outgoing.GetPixels();
  std::array<double, FaceCount> faceTotal{};
  for (const CubePixel& pixel : out)
  {
    for (int a = 0; a < 3; ++a)
    {
      faceTotal[pixel.ReceivingFace[a]] += pixel.SolidAngle * pixel.FaceShare[a];
    }
  }
  const int pixels = this->Tables.GetNumberOfPixels();
  std::vector<double> level(static_cast<std::size_t>(pixels) * FaceCount, 0.0);
  std::vector<double> phase(out.size());
  for (int k = 0; k < pixels; ++k)
  {
    // Light arriving along pixel k travels along -d_k; the scattering cosine to an outgoing
    // direction w is -d_k . w. Normalise on the discrete sphere so that nothing is created.
    const std::array<double, 3>& d = this->Tables.GetPixel(k).Direction;
    double norm = 0.0;
    for (std::size_t j = 0; j < out.size(); ++j)
    {
      const std::array<double, 3>& w = out[j].Direction;
      phase[j] = HenyeyGreenstein(g, -(d[0] * w[0] + d[1] * w[1] + d[2] * w[2]));
      norm += out[j].SolidAngle * phase[j];
    }
    double* row = level.data() + static_cast<std::size_t>(k) * FaceCount;
    for (std::size_t j = 0; j < out.size(); ++j)
    {
      for (int a = 0; a < 3; ++a)
      {
        row[out[j].ReceivingFace[a]] += out[j].SolidAngle * out[j].FaceShare[a] * phase[j] / norm;
      }
    }
    for (int f = 0; f < FaceCount; ++f)
    {
      row[f] *= 4.0 * M_PI / faceTotal[f];
    }
  }
  return level;
}

void PhaseTables::Prepare(const std::vector<float>& anisotropy)
{
  for (float g : anisotropy)
  {
    if (g == 0.0f)
    {
      continue;
    }
    const double position = g / LevelSpacing;
    for (int index :
      { static_cast<int>(std::floor(position)), static_cast<int>(std::ceil(position)) })
    {
      if (index != 0 && this->Levels.find(index) == this->Levels.end())
      {
        this->Levels[index] = this->BuildLevel(LevelAsymmetry(index));
      }
    }
  }
}

std::vector<double> PhaseTables::GetLevel(int index) const
{
  if (index == 0)
  {
    return std::vector<double>(
      static_cast<std::size_t>(this->Tables.GetNumberOfPixels()) * FaceCount, 1.0);
  }
  const auto found = this->Levels.find(index);
  return found != this->Levels.end() ? found->second : this->BuildLevel(LevelAsymmetry(index));
}

std::array<double, FaceCount> PhaseTables::Lookup(double g, int k) const
{
  std::array<double, FaceCount> weights;
  const double position = g / LevelSpacing;
  const int below = static_cast<int>(std::floor(position));
  const double t = position - below;
  for (int f = 0; f < FaceCount; ++f)
  {
    const auto value = [&](int index)
    { return index == 0 ? 1.0 : this->Levels.at(index)[k * FaceCount + f]; };
    weights[f] = t == 0.0 ? value(below) : (1.0 - t) * value(below) + t * value(below + 1);
  }
  return weights;
}

} // namespace globalcube
