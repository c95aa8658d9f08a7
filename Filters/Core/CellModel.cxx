// SPDX-License-Identifier: BSD-3-Clause
#include "CellModel.h"

#include <cmath>
#include <vector>

namespace globalcube
{
namespace
{
/**
 * Collision probability of a beam along @p pixel divided by sigma_t times the mean chord:
 * (1 - <exp(-sigma s)>) / (sigma <s>) over the voxel's chord distribution. 1 at sigma = 0,
 * 0 at sigma = infinity.
 */
double ChordAbsorptionRatio(double sigma, const CubePixel& pixel)
{
  if (std::isinf(sigma))
  {
    return 0.0;
  }
  double ratio = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    const double x = sigma * pixel.ChordNode[j];
    ratio += pixel.ChordWeight[j] * (x < 1e-8 ? pixel.ChordNode[j] * (1.0 - 0.5 * x)
                                              : -std::expm1(-x) / sigma);
  }
  return ratio / pixel.MeanChord;
}
} // namespace

CellModel::CellModel(const CubeTables& tables)
  : Tables(tables)
{
}

double CellModel::SurfaceEscapeProbability(double albedo)
{
  const double s = std::sqrt(std::fmax(0.0, 1.0 - albedo));
  return s / (2.0 * (1.0 + s));
}

double CellModel::UniformEscapeProbability(double extinction) const
{
  double sum = 0.0;
  for (const CubePixel& pixel : this->Tables.GetPixels())
  {
    sum += pixel.SolidAngle * ChordAbsorptionRatio(extinction, pixel);
  }
  return sum / (4.0 * M_PI);
}

void CellModel::Update(const CellMaterial& material, const Gather& gather, CellUpdate& result) const
{
  const double sigma = material.Extinction;
  const bool opaque = std::isinf(sigma);
  const double volume = this->Tables.GetVoxelVolume();
  const int pixels = this->Tables.GetNumberOfPixels();
  const int stride = gather.Stride;

  // The per-pixel functions of sigma: collision probability ratio and half-chord transmittance,
  // and from them P_u. Neighbouring receivers mostly share their material, so the last ones are
  // kept per thread (keyed by the tables too: one thread may serve several solves).
  struct SigmaFunctions
  {
    std::uint64_t Tables = 0;
    double Sigma = -1.0;
    std::vector<double> Ratio;
    std::vector<double> HalfChordTransmittance;
    double UniformEscape = 1.0;
  };
  thread_local SigmaFunctions cache;
  if (cache.Tables != this->Tables.GetIdentity() || !(cache.Sigma == sigma))
  {
    cache.Tables = this->Tables.GetIdentity();
    cache.Sigma = sigma;
    cache.Ratio.resize(pixels);
    cache.HalfChordTransmittance.resize(pixels);
    double escapeSum = 0.0;
    for (int k = 0; k < pixels; ++k)
    {
      const CubePixel& pixel = this->Tables.GetPixel(k);
      cache.Ratio[k] = ChordAbsorptionRatio(sigma, pixel);
      cache.HalfChordTransmittance[k] = std::exp(-sigma * this->Tables.GetReceiverExit(k));
      escapeSum += pixel.SolidAngle * cache.Ratio[k];
    }
    cache.UniformEscape = escapeSum / (4.0 * M_PI);
  }
  const std::vector<double>& ratios = cache.Ratio;
  const double uniformEscape = cache.UniformEscape;

  // Per pixel, the power weight A_perp (1 - <exp(-sigma s)>) is the collision cross-section of the
  // voxel for light along the pixel. Means of the incident radiance use it divided by sigma
  // (finite at sigma = 0); opaque voxels use A_perp itself.
  double meanNumerator = 0.0;
  double meanDenominator = 0.0;
  double collided = 0.0;
  double escaped = 0.0;
  // G at the receiver's centre: what arrives through the half chord of the receiver itself, which
  // shows its own (mean) radiance, plus the gathered light attenuated along that half chord.
  double centreIncident = 0.0;
  double centreOwnShare = 0.0;
  std::array<double, FaceCount> faceNumerator{};
  std::array<double, FaceCount> faceDenominator{};
  std::array<double, FaceCount> facePower{};
  for (int k = 0; k < pixels; ++k)
  {
    const CubePixel& pixel = this->Tables.GetPixel(k);
    const double ratio = ratios[k];
    const double meanWeight = pixel.SolidAngle * (opaque ? pixel.ProjectedArea : volume * ratio);
    const double powerWeight =
      pixel.SolidAngle * (opaque ? pixel.ProjectedArea : sigma * volume * ratio);
    const double radiance = gather.Radiance ? gather.Radiance[k * stride] : 0.0;
    const double halfChordTransmittance = cache.HalfChordTransmittance[k];
    centreIncident += pixel.SolidAngle * halfChordTransmittance * radiance;
    centreOwnShare += pixel.SolidAngle * (1.0 - halfChordTransmittance);
    double leavingRadiance = 0.0;
    double entering = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const int f = pixel.ReceivingFace[a];
      const double share = pixel.FaceShare[a];
      // Light uniformly collided (P_u) is what the centre ray saw; light collided at the face is
      // what reaches that face past its neighbour.
      const double faceRadiance = gather.FaceRadiance
        ? uniformEscape * radiance +
          (1.0 - uniformEscape) * gather.FaceRadiance[(3 * k + a) * stride]
        : radiance;
      entering += share * faceRadiance;
      faceNumerator[f] += meanWeight * share * faceRadiance;
      faceDenominator[f] += meanWeight * share;
      facePower[f] += powerWeight * share;
      if (gather.PreviousFaces)
      {
        // What leaves along the pixel is what the other voxels' rays see of this one: every face
        // facing the pixel, by projected area (eq. 30).
        leavingRadiance += share * gather.PreviousFaces[f * stride];
      }
    }
    meanNumerator += meanWeight * entering;
    meanDenominator += meanWeight;
    collided += powerWeight * entering;
    if (gather.BoundaryTransmittance)
    {
      escaped += powerWeight * leavingRadiance * gather.BoundaryTransmittance[k * stride];
    }
  }

  const double a = material.Albedo;
  const double collisionEscape =
    uniformEscape + (1.0 - uniformEscape) * SurfaceEscapeProbability(a);
  const double denominator = 1.0 - a + a * collisionEscape;
  // denominator == 0 only for an opaque conservative voxel: it reflects all it collides and must
  // not emit (Medium::Validate rejects that), so Q e is 0 and R is 1 there.
  const double gain = denominator > 0.0 ? 1.0 / denominator : 0.0;
  const double reflectance = denominator > 0.0 ? a * collisionEscape / denominator : 1.0;
  const double meanIncident = meanNumerator / meanDenominator;
  const double emitted = gain * material.Emission;

  double leaving = 0.0;
  double meanRadiance = 0.0;
  double emittingArea = 0.0;
  for (int f = 0; f < FaceCount; ++f)
  {
    const double faceIncident = faceNumerator[f] / faceDenominator[f];
    const double value =
      emitted + reflectance * (uniformEscape * meanIncident + (1.0 - uniformEscape) * faceIncident);
    result.Faces[f] = value;
    leaving += value * facePower[f];
    meanRadiance += value * faceDenominator[f];
    emittingArea += faceDenominator[f];
  }
  meanRadiance /= emittingArea;

  double emittingPower = 0.0;
  for (double p : facePower)
  {
    emittingPower += p;
  }
  result.MeanRadiance = meanRadiance;
  result.IncidentRadiation = centreIncident + centreOwnShare * meanRadiance;
  result.EmittedPower = opaque ? emitted * emittingPower
                               : 4.0 * M_PI * sigma * material.Emission * volume;
  result.CollidedPower = collided;
  result.LeavingPower = leaving;
  result.AbsorbedPower = result.EmittedPower + collided - leaving;
  result.EscapedPower = escaped;
}

} // namespace globalcube
