// SPDX-License-Identifier: BSD-3-Clause
#include "FirstScattering.h"

#include "CellModel.h"
#include "CpuSweep.h"
#include "CubeTables.h"
#include "Distribution.h"
#include "FaceSlots.h"
#include "FixedPointSums.h"
#include "Medium.h"
#include "PhaseTables.h"
#include "VoxelTraversal.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace globalcube
{
namespace
{
/// Per value in FirstScattering::Shape: the lobe's axis and its asymmetry.
constexpr std::size_t ShapeWidth = 4;

/// The lobe @p shape along @p sign times @p direction (a direction of travel): 4 pi times its
/// phase function, whose mean over the sphere is 1.
inline double LobeAlong(const float* shape, const std::array<double, 3>& direction, double sign)
{
  const double mu =
    sign * (shape[0] * direction[0] + shape[1] * direction[1] + shape[2] * direction[2]);
  return 4.0 * M_PI * PhaseTables::HenyeyGreenstein(shape[3], mu);
}
} // namespace

/**
 * Every receiver's rays and face slots, walked as the CPU sweep walks them (VoxelTraversal.h,
 * FaceSlots.h), seeing only the lobes. Counting (Collected set): the cross-section with which
 * the receiver's collided power takes each lobe it sees, added to that lobe, and the escape
 * cross-section of the receiver's own lobe along its rays (the mirror of the gather, as in the
 * transport balance's backward pass). Gathering: the lobes' light per pixel and face slot,
 * scaled conservative, into the receiver's cell model.
 */
template <int Channels>
class FirstScattering::Pass
{
public:
  Pass(FirstScattering& scattering, FixedPointSums* collected, std::vector<double>& escape)
    : Scattering(scattering)
    , Collected(collected)
    , Escape(escape)
  {
    for (const CubePixel& pixel : scattering.Tables.GetPixels())
    {
      this->Walks.push_back(MakePixelWalk(pixel, scattering.TheMedium.GetExtent()));
    }
  }

  void Initialize()
  {
    const std::size_t values =
      static_cast<std::size_t>(this->Scattering.Tables.GetNumberOfPixels()) * Channels;
    this->Weights.Local().assign(values, 0.0);
    this->Radiance.Local().assign(values, 0.0f);
    this->FaceRadiance.Local().assign(3 * values, 0.0f);
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    const Medium& medium = this->Scattering.TheMedium;
    const CubeTables& tables = this->Scattering.Tables;
    const int pixels = tables.GetNumberOfPixels();
    std::vector<double>& weights = this->Weights.Local();
    for (vtkIdType r = begin; r < end; ++r)
    {
      const std::size_t p = static_cast<std::size_t>(r);
      const float* sigma = medium.Extinction.data() + p * Channels;
      if (this->Collected &&
        std::all_of(sigma, sigma + Channels, [](float s) { return s == 0.0f; }))
      {
        continue; // collects nothing, and has no lobe
      }
      Receiver receiver;
      receiver.Voxel = p;
      receiver.Index = medium.Coordinates(p);
      receiver.Thick =
        ThickChannelsOf<Channels>(medium, p, this->Scattering.Cell.GetOptions().ShadeAllFaces);
      for (int c = 0; c < Channels; ++c)
      {
        const CellModel::PowerWeights power = this->Scattering.Cell.GetPowerWeights(sigma[c]);
        receiver.UniformEscape[c] = power.UniformEscape;
        for (int k = 0; k < pixels; ++k)
        {
          weights[k * Channels + c] = power.PerPixel[k];
        }
      }
      bool lit = false;
      for (int k = 0; k < pixels; ++k)
      {
        lit = this->Receive(receiver, k, weights.data() + k * Channels) || lit;
      }
      if (!this->Collected && lit)
      {
        this->Update(p);
      }
    }
  }

  void Reduce() {}

private:
  struct Receiver
  {
    std::size_t Voxel;
    std::array<int, 3> Index;
    ThickChannels<Channels> Thick;
    double UniformEscape[Channels];
  };

  /**
   * Pixel @p k of @p receiver, whose collided power weights it by @p weight per channel: its
   * centre ray, and for each receiving face that sees the neighbour (FaceSlots.h) that
   * neighbour's half chord and its own ray. Counting, each lobe seen gets its share of the
   * weight, and the receiver's own lobe its escape along the pixel; gathering, the pixel's light
   * and its slots' are set. Returns whether any lobe's light arrived (gathering).
   */
  bool Receive(const Receiver& receiver, int k, const double* weight)
  {
    const CubePixel& pixel = this->Scattering.Tables.GetPixel(k);
    const Medium& medium = this->Scattering.TheMedium;
    const std::array<int, 3>& extent = medium.GetExtent();
    const std::size_t p = receiver.Voxel;
    SlotLight light[3];
    double onRay[Channels];
    BackwardSlots<Channels>(
      pixel, receiver.Thick, receiver.Index, extent, weight, receiver.UniformEscape, light, onRay);
    double centre[Channels];
    float transmittance[Channels];
    this->WalkRay(k, receiver.Index, p, onRay, centre, transmittance);

    float* radiance = this->Radiance.Local().data() + k * Channels;
    float* faceRadiance = this->FaceRadiance.Local().data() + 3 * k * Channels;
    const std::ptrdiff_t stride[3] = { 1, extent[0],
      static_cast<std::ptrdiff_t>(extent[0]) * extent[1] };
    const float halfChord = static_cast<float>(this->Scattering.Tables.GetReceiverExit(k));
    bool lit = false;
    double escape[Channels];
    for (int c = 0; c < Channels; ++c)
    {
      radiance[c] = static_cast<float>(centre[c]);
      lit = lit || centre[c] > 0.0;
      escape[c] = weight[c] * receiver.UniformEscape[c] * transmittance[c];
    }
    for (int a = 0; a < 3; ++a)
    {
      const double share = pixel.FaceShare[a];
      float* slot = faceRadiance + a * Channels;
      double slotLight[Channels];
      float slotTransmittance[Channels];
      for (int c = 0; c < Channels; ++c)
      {
        const bool vacuum = light[a] == SlotLight::Vacuum;
        slotLight[c] = vacuum ? 0.0 : centre[c];
        slotTransmittance[c] = vacuum ? 1.0f : transmittance[c];
      }
      if (light[a] == SlotLight::Neighbour && share > 0.0)
      {
        const std::size_t n = p + (pixel.Direction[a] > 0.0 ? 1 : -1) * stride[a];
        double onNeighbourRay[Channels];
        float through[Channels];
        for (int c = 0; c < Channels; ++c)
        {
          through[c] = ExpNegative(medium.Extinction[n * Channels + c] * halfChord);
          const double faceWeight =
            receiver.Thick.Channel[c] ? weight[c] * share * (1.0 - receiver.UniformEscape[c]) : 0.0;
          onNeighbourRay[c] = faceWeight * through[c];
          if (receiver.Thick.Channel[c])
          {
            // The neighbour's half chord shows its own lobe.
            this->See(
              n * Channels + c, faceWeight, 1.0f - through[c], pixel.Direction, slotLight[c]);
          }
        }
        double beyond[Channels];
        float beyondTransmittance[Channels];
        this->WalkRay(k, NeighbourAlong(pixel, a, receiver.Index), n, onNeighbourRay, beyond,
          beyondTransmittance);
        for (int c = 0; c < Channels; ++c)
        {
          if (receiver.Thick.Channel[c])
          {
            slotLight[c] = slotLight[c] - centre[c] + through[c] * beyond[c];
            slotTransmittance[c] = through[c] * beyondTransmittance[c];
          }
        }
      }
      for (int c = 0; c < Channels; ++c)
      {
        slot[c] = static_cast<float>(slotLight[c]);
        lit = lit || slotLight[c] > 0.0;
        escape[c] += weight[c] * share * (1.0 - receiver.UniformEscape[c]) * slotTransmittance[c];
      }
    }
    if (this->Collected)
    {
      // The receiver's own lobe leaves along the pixel through the same blend of centre ray and
      // face slots, and escapes past what they cross.
      for (int c = 0; c < Channels; ++c)
      {
        const std::size_t n = p * Channels + c;
        if (this->Scattering.Lobes[n])
        {
          this->Escape[n] += escape[c] *
            LobeAlong(this->Scattering.Shape.data() + n * ShapeWidth, pixel.Direction, 1.0);
        }
      }
    }
    return lit;
  }

  /**
   * Value @p m seen with opacity @p opacity (the transmittance before it included) along a ray of
   * @p direction whose light travels back to the receiver: counting, its lobe gets @p weight
   * times that; gathering, its light is added to @p light.
   */
  void See(std::size_t m, double weight, double opacity, const std::array<double, 3>& direction,
    double& light)
  {
    if (!this->Scattering.Lobes[m] || !(opacity > 0.0))
    {
      return;
    }
    const double seen =
      opacity * LobeAlong(this->Scattering.Shape.data() + m * ShapeWidth, direction, -1.0);
    if (this->Collected)
    {
      if (weight > 0.0)
      {
        this->Collected->Add(m, weight * seen);
      }
    }
    else
    {
      light += this->Scattering.Strength[m] * seen;
    }
  }

  /// The ray of pixel @p k from voxel @p ijk (index @p start), weighted by @p weight per channel
  /// (counting): the lobes' light it gathers, @p light, and its transmittance to the boundary.
  void WalkRay(int k, const std::array<int, 3>& ijk, std::size_t start, const double* weight,
    double* light, float* transmittance)
  {
    const Medium& medium = this->Scattering.TheMedium;
    const std::array<double, 3>& direction = this->Scattering.Tables.GetPixel(k).Direction;
    const float* extinction = medium.Extinction.data();
    for (int c = 0; c < Channels; ++c)
    {
      light[c] = 0.0;
      transmittance[c] = 1.0f;
    }
    globalcube::WalkRay(this->Scattering.Tables, k, this->Walks[k], ijk, medium.GetExtent(), start,
      [&](std::ptrdiff_t q, float chord, const std::array<float, 3>&)
      {
        bool blocked = true;
        for (int c = 0; c < Channels; ++c)
        {
          const std::size_t m = static_cast<std::size_t>(q) * Channels + c;
          const float through = ExpNegative(extinction[m] * chord);
          this->See(m, weight[c], transmittance[c] * (1.0f - through), direction, light[c]);
          transmittance[c] *= through;
          blocked = blocked && transmittance[c] == 0.0f;
        }
        return !blocked;
      });
  }

  /// The cell model of receiver @p p from the lobes' light along its pixels and face slots.
  void Update(std::size_t p)
  {
    const Medium& medium = this->Scattering.TheMedium;
    FirstScattering& out = this->Scattering;
    for (int c = 0; c < Channels; ++c)
    {
      const std::size_t n = p * Channels + c;
      CellModel::Gather gather;
      gather.Radiance = this->Radiance.Local().data() + c;
      gather.FaceRadiance = this->FaceRadiance.Local().data() + c;
      gather.Stride = Channels;
      CellUpdate update;
      out.Cell.Update(
        { medium.Extinction[n], medium.Albedo[n], 0.0, medium.Anisotropy[n] }, gather, update);
      for (int f = 0; f < FaceCount; ++f)
      {
        out.ScatteredFaces[(p * FaceCount + f) * Channels + c] =
          static_cast<float>(update.Faces[f]);
      }
      out.IncidentRadiation[n] = static_cast<float>(update.IncidentRadiation);
      out.Radiosity[n] = static_cast<float>(update.MeanRadiance);
      out.AbsorbedPower[n] = update.AbsorbedPower;
    }
  }

  FirstScattering& Scattering;
  FixedPointSums* Collected;
  std::vector<double>& Escape;
  std::vector<PixelWalk> Walks;
  vtkSMPThreadLocal<std::vector<double>> Weights;
  vtkSMPThreadLocal<std::vector<float>> Radiance;
  vtkSMPThreadLocal<std::vector<float>> FaceRadiance;
};

bool FirstScattering::HasLobe(const Medium& medium, std::size_t n)
{
  const float sigma = medium.Extinction[n];
  return medium.Anisotropy[n] != 0.0f && medium.Albedo[n] > 0.0f && sigma > 0.0f &&
    std::isfinite(sigma);
}

bool FirstScattering::AnyLobe(const Medium& medium)
{
  for (std::size_t n = 0; n < medium.Extinction.size(); ++n)
  {
    if (HasLobe(medium, n))
    {
      return true;
    }
  }
  return false;
}

std::size_t FirstScattering::EstimateMemory(const Medium& medium)
{
  const std::size_t values = medium.GetNumberOfVoxels() * medium.GetNumberOfChannels();
  const std::size_t results = sizeof(std::uint8_t) + ShapeWidth * sizeof(float) +
    FaceCount * sizeof(float) + 2 * sizeof(float) + 3 * sizeof(double);
  const std::size_t counting = sizeof(std::atomic<std::int64_t>) + sizeof(std::int64_t) +
    sizeof(double); // the collected sums, their reduction copy, the escape
  return values * (results + counting);
}

FirstScattering::FirstScattering(
  const Medium& medium, const CubeTables& tables, const CellModel& cell)
  : TheMedium(medium)
  , Tables(tables)
  , Cell(cell)
{
}

bool FirstScattering::Compute(const std::vector<float>& source, const std::vector<float>& arrival,
  const Progress& progress, const Distribution* processes)
{
  const Medium& medium = this->TheMedium;
  const std::size_t values = medium.Extinction.size();
  this->Lobes.assign(values, 0);
  this->Shape.assign(values * ShapeWidth, 0.0f);
  this->Strength.assign(values, 0.0);
  this->ScatteredFaces.assign(values * FaceCount, 0.0f);
  this->IncidentRadiation.assign(values, 0.0f);
  this->Radiosity.assign(values, 0.0f);
  this->AbsorbedPower.assign(values, 0.0);
  this->EscapedPower.assign(values, 0.0);
  this->NumberOfLobes = 0;
  for (std::size_t n = 0; n < values; ++n)
  {
    if (!HasLobe(medium, n))
    {
      continue;
    }
    const float* mean = arrival.data() + 3 * n;
    const double length = std::sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]);
    float* shape = this->Shape.data() + n * ShapeWidth;
    for (int a = 0; a < 3; ++a)
    {
      shape[a] = length > 0.0 ? static_cast<float>(mean[a] / length) : (a == 0 ? 1.0f : 0.0f);
    }
    // The single-scattered light's first moment: g times the mean cosine of the arriving light.
    shape[3] = static_cast<float>(medium.Anisotropy[n] * std::min(1.0, length));
    this->Lobes[n] = 1;
  }
  return medium.GetNumberOfChannels() == 3 ? this->Run<3>(source, progress, processes)
                                           : this->Run<1>(source, progress, processes);
}

template <int Channels>
bool FirstScattering::Run(
  const std::vector<float>& source, const Progress& progress, const Distribution* processes)
{
  const Medium& medium = this->TheMedium;
  const std::size_t voxels = medium.GetNumberOfVoxels();
  const std::size_t values = voxels * Channels;
  const int pixels = this->Tables.GetNumberOfPixels();
  // Per lobe: the power its b sends (the cell model's leaving power), and the cross-section with
  // which the lobe's shape sends (the same sum over the pixels' directions).
  std::vector<double> sent(values, 0.0);
  std::vector<double> sending(values, 0.0);
  double largest = 0.0;
  for (std::size_t n = 0; n < values; ++n)
  {
    if (!this->Lobes[n])
    {
      continue;
    }
    const std::size_t voxel = n / Channels;
    const int c = static_cast<int>(n % Channels);
    const CellModel::PowerWeights power = this->Cell.GetPowerWeights(medium.Extinction[n]);
    for (int f = 0; f < FaceCount; ++f)
    {
      sent[n] += power.PerFace[f] * source[(voxel * FaceCount + f) * Channels + c];
    }
    if (!(sent[n] > 0.0))
    {
      this->Lobes[n] = 0;
      continue;
    }
    for (int k = 0; k < pixels; ++k)
    {
      sending[n] += power.PerPixel[k] *
        LobeAlong(this->Shape.data() + n * ShapeWidth, this->Tables.GetPixel(k).Direction, 1.0);
    }
    largest = std::max(largest, sending[n]);
  }
  if (!(largest > 0.0))
  {
    return true;
  }

  const std::pair<std::size_t, std::size_t> own = OwnShare(processes, voxels);
  const std::size_t receivers = own.second - own.first;
  const std::size_t batch = ReceiverBatch(receivers, pixels);
  const auto run = [&](Pass<Channels>& pass, double from)
  {
    for (std::size_t begin = own.first; begin < own.second; begin += batch)
    {
      const std::size_t end = std::min(own.second, begin + batch);
      vtkSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end), pass);
      if (progress && !progress(from + 0.5 * static_cast<double>(end - own.first) / receivers))
      {
        return false;
      }
    }
    return true;
  };
  FixedPointSums collected(values, largest);
  std::vector<double> escape(values, 0.0);
  Pass<Channels> counting(*this, &collected, escape);
  if (!run(counting, 0.0))
  {
    return false;
  }
  if (processes)
  {
    collected.Reduce(*processes);
    GatherShares(processes, voxels, Channels, escape);
  }
  bool first = true;
  for (std::size_t n = 0; n < values; ++n)
  {
    const double seen = collected.Get(n) + escape[n];
    if (!this->Lobes[n] || !(seen > 0.0))
    {
      this->Lobes[n] = 0;
      continue;
    }
    ++this->NumberOfLobes;
    this->Strength[n] = sent[n] / seen;
    this->EscapedPower[n] = this->Strength[n] * escape[n];
    const double correction = sending[n] / seen;
    this->SmallestCorrection = first ? correction : std::min(this->SmallestCorrection, correction);
    this->LargestCorrection = first ? correction : std::max(this->LargestCorrection, correction);
    first = false;
  }
  Pass<Channels> gathering(*this, nullptr, escape);
  if (!run(gathering, 0.5))
  {
    return false;
  }
  GatherShares(processes, voxels, FaceCount * Channels, this->ScatteredFaces);
  GatherShares(processes, voxels, Channels, this->IncidentRadiation);
  GatherShares(processes, voxels, Channels, this->Radiosity);
  GatherShares(processes, voxels, Channels, this->AbsorbedPower);
  return true;
}

} // namespace globalcube
