// SPDX-License-Identifier: BSD-3-Clause
#include "CellModel.h"

#include "HalfSpace.h"
#include "Medium.h"

#include <vtkSMPTools.h>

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
    ratio += pixel.ChordWeight[j] *
      (x < 1e-8 ? pixel.ChordNode[j] * (1.0 - 0.5 * x) : -std::expm1(-x) / sigma);
  }
  return ratio / pixel.MeanChord;
}
} // namespace

CellModel::CellModel(
  const CubeTables& tables, const PhaseTables* phase, const CellModelOptions& options)
  : Tables(tables)
  , Phase(phase)
  , Options(options)
{
}

/// Everything about a voxel that depends only on its extinction (see FunctionsOf).
struct CellModel::SigmaFunctions
{
  std::uint64_t Tables = 0;
  double Sigma = -1.0;
  std::vector<double> MeanWeight;
  std::vector<double> PowerWeight;
  std::vector<double> HalfChordTransmittance;
  double UniformEscape = 1.0;
  double MeanDenominator = 0.0;
  double CentreOwnShare = 0.0;
  std::array<double, FaceCount> FaceDenominator{};
  std::array<double, FaceCount> FacePower{};
  double EmittingPower = 0.0;
};

const CellModel::SigmaFunctions& CellModel::FunctionsOf(double sigma) const
{
  // Everything that depends only on sigma: per pixel the collision weights and the half-chord
  // transmittance, per face the weights' sums, and P_u. Neighbouring receivers mostly share their
  // material, so the last ones are kept per thread (keyed by the tables too: one thread may serve
  // several solves).
  //
  // Per pixel, the power weight A_perp (1 - <exp(-sigma s)>) is the collision cross-section of the
  // voxel for light along the pixel. Means of the incident radiance use it divided by sigma
  // (finite at sigma = 0); opaque voxels use A_perp itself.
  thread_local SigmaFunctions cache;
  const bool opaque = std::isinf(sigma);
  const double volume = this->Tables.GetVoxelVolume();
  const int pixels = this->Tables.GetNumberOfPixels();
  if (cache.Tables != this->Tables.GetIdentity() || !(cache.Sigma == sigma))
  {
    cache.Tables = this->Tables.GetIdentity();
    cache.Sigma = sigma;
    cache.MeanWeight.resize(pixels);
    cache.PowerWeight.resize(pixels);
    cache.HalfChordTransmittance.resize(pixels);
    cache.FaceDenominator.fill(0.0);
    cache.FacePower.fill(0.0);
    double escapeSum = 0.0;
    cache.MeanDenominator = 0.0;
    cache.CentreOwnShare = 0.0;
    for (int k = 0; k < pixels; ++k)
    {
      const CubePixel& pixel = this->Tables.GetPixel(k);
      const double ratio = ChordAbsorptionRatio(sigma, pixel);
      escapeSum += pixel.SolidAngle * ratio;
      cache.MeanWeight[k] = pixel.SolidAngle * (opaque ? pixel.ProjectedArea : volume * ratio);
      cache.PowerWeight[k] =
        pixel.SolidAngle * (opaque ? pixel.ProjectedArea : sigma * volume * ratio);
      cache.HalfChordTransmittance[k] = std::exp(-sigma * this->Tables.GetReceiverExit(k));
      cache.CentreOwnShare += pixel.SolidAngle * (1.0 - cache.HalfChordTransmittance[k]);
      cache.MeanDenominator += cache.MeanWeight[k];
      for (int a = 0; a < 3; ++a)
      {
        cache.FaceDenominator[pixel.ReceivingFace[a]] += cache.MeanWeight[k] * pixel.FaceShare[a];
        cache.FacePower[pixel.ReceivingFace[a]] += cache.PowerWeight[k] * pixel.FaceShare[a];
      }
    }
    cache.UniformEscape = escapeSum / (4.0 * M_PI);
    cache.EmittingPower = 0.0;
    for (double p : cache.FacePower)
    {
      cache.EmittingPower += p;
    }
  }
  return cache;
}

double CellModel::UniformEscapeProbability(double extinction) const
{
  return this->FunctionsOf(extinction).UniformEscape;
}

CellModel::PowerWeights CellModel::GetPowerWeights(double sigma) const
{
  const SigmaFunctions& functions = this->FunctionsOf(sigma);
  return { functions.PowerWeight, functions.FacePower, functions.UniformEscape };
}

double CellModel::CollisionCrossSection(double sigma, const CubePixel& pixel)
{
  return std::isinf(sigma)
    ? pixel.ProjectedArea
    : sigma * pixel.ProjectedArea * pixel.MeanChord * ChordAbsorptionRatio(sigma, pixel);
}

void CellModel::Update(const CellMaterial& material, const Gather& gather, CellUpdate& result) const
{
  const double sigma = material.Extinction;
  const bool opaque = std::isinf(sigma);
  const double volume = this->Tables.GetVoxelVolume();
  const int pixels = this->Tables.GetNumberOfPixels();
  const int stride = gather.Stride;

  const SigmaFunctions& cache = this->FunctionsOf(sigma);
  const double uniformEscape = cache.UniformEscape;
  const bool anisotropic =
    (material.Anisotropy != 0.0 || this->Options.PhaseEverywhere) && this->Phase;

  double meanNumerator = 0.0;
  double collided = 0.0;
  // G at the receiver's centre: what arrives through the half chord of the receiver itself, which
  // shows its own (mean) radiance, plus the gathered light attenuated along that half chord.
  double centreIncident = 0.0;
  std::array<double, FaceCount> faceNumerator{};
  std::array<double, FaceCount> scatteredNumerator{};
  for (int k = 0; k < pixels; ++k)
  {
    const CubePixel& pixel = this->Tables.GetPixel(k);
    const double meanWeight = cache.MeanWeight[k];
    const double radiance = gather.Radiance ? gather.Radiance[k * stride] : 0.0;
    centreIncident += pixel.SolidAngle * cache.HalfChordTransmittance[k] * radiance;
    double entering = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const int f = pixel.ReceivingFace[a];
      const double share = pixel.FaceShare[a];
      // Light uniformly collided (P_u) is what the centre ray saw; light collided at the face is
      // what reaches that face past its neighbour.
      const double faceRadiance = gather.FaceRadiance ? uniformEscape * radiance +
          (1.0 - uniformEscape) * gather.FaceRadiance[(3 * k + a) * stride]
                                                      : radiance;
      entering += share * faceRadiance;
      faceNumerator[f] += meanWeight * share * faceRadiance;
    }
    meanNumerator += meanWeight * entering;
    collided += cache.PowerWeight[k] * entering;
    if (anisotropic && entering != 0.0)
    {
      // The phase function's share of this pixel's light per face, renormalised so that the
      // scattered power is exactly the collided power for this voxel's own face weights.
      const std::array<double, FaceCount> weights = this->Phase->Lookup(material.Anisotropy, k);
      // (FaceDenominator is FacePower / sigma: the same ratio, and finite at sigma = 0.)
      double total = 0.0;
      for (int f = 0; f < FaceCount; ++f)
      {
        total += cache.FaceDenominator[f] * weights[f];
      }
      const double normalise = cache.MeanDenominator / total;
      for (int f = 0; f < FaceCount; ++f)
      {
        scatteredNumerator[f] += meanWeight * entering * weights[f] * normalise;
      }
    }
  }

  const double a = material.Albedo;
  const double collisionEscape =
    uniformEscape + (1.0 - uniformEscape) * HalfSpace::EscapeProbability(a);
  const double denominator = 1.0 - a + a * collisionEscape;
  // denominator == 0 only for an opaque conservative voxel: it reflects all it collides and must
  // not emit (Medium::Validate rejects that), so Q e is 0 and R is 1 there.
  const double gain = denominator > 0.0 ? 1.0 / denominator : 0.0;
  const double reflectance = denominator > 0.0 ? a * collisionEscape / denominator : 1.0;
  const double meanIncident = meanNumerator / cache.MeanDenominator;
  const double emitted = gain * material.Emission;

  double leaving = 0.0;
  double meanRadiance = 0.0;
  double emittingArea = 0.0;
  for (int f = 0; f < FaceCount; ++f)
  {
    const double faceIncident = faceNumerator[f] / cache.FaceDenominator[f];
    const double scattered =
      anisotropic ? scatteredNumerator[f] / cache.MeanDenominator : meanIncident;
    const double value =
      emitted + reflectance * (uniformEscape * scattered + (1.0 - uniformEscape) * faceIncident);
    result.Faces[f] = value;
    leaving += value * cache.FacePower[f];
    meanRadiance += value * cache.FaceDenominator[f];
    emittingArea += cache.FaceDenominator[f];
  }
  meanRadiance /= emittingArea;

  result.MeanRadiance = meanRadiance;
  result.IncidentRadiation = centreIncident + cache.CentreOwnShare * meanRadiance;
  result.EmittedPower =
    opaque ? emitted * cache.EmittingPower : 4.0 * M_PI * sigma * material.Emission * volume;
  result.CollidedPower = collided;
  result.LeavingPower = leaving;
  result.AbsorbedPower = result.EmittedPower + collided - leaving;
}

void EmissionFaces(const Medium& medium, const CellModel& cell, std::vector<float>& faces)
{
  const int channels = medium.GetNumberOfChannels();
  const std::size_t values = medium.GetNumberOfVoxels() * channels;
  faces.assign(values * FaceCount, 0.0f);
  vtkSMPTools::For(0, static_cast<vtkIdType>(values),
    [&](vtkIdType begin, vtkIdType end)
    {
      CellUpdate update;
      for (vtkIdType n = begin; n < end; ++n)
      {
        if (medium.Emission[n] == 0.0f)
        {
          continue;
        }
        const CellMaterial material = { medium.Extinction[n], medium.Albedo[n], medium.Emission[n],
          medium.Anisotropy[n] };
        cell.Update(material, CellModel::Gather(), update);
        const vtkIdType voxel = n / channels;
        const int c = static_cast<int>(n % channels);
        for (int f = 0; f < FaceCount; ++f)
        {
          faces[(voxel * FaceCount + f) * channels + c] = static_cast<float>(update.Faces[f]);
        }
      }
    });
}

} // namespace globalcube
