// SPDX-License-Identifier: BSD-3-Clause
#include "CpuSweep.h"

#include "CellModel.h"
#include "CubeTables.h"
#include "FaceSlots.h"
#include "GatherPyramid.h"
#include "Medium.h"
#include "MultiLevelRay.h"
#include "TransportBalance.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>

namespace globalcube
{
namespace
{
/// One Jacobi sweep over a range of receivers: gather every pixel, then update the voxel.
template <int Channels>
class SweepFunctor
{
public:
  /// @p previous: the faces gathered, @p shown: the same as the gathers see them
  /// (TransportBalance).
  SweepFunctor(const Medium& medium, const CubeTables& tables, const CellModel& cell,
    const std::vector<PixelWalk>& walks, const float* previous, const float* shown,
    const CoarseView& coarse, const std::size_t* receivers, SweepOutputs& outputs)
    : TheMedium(medium)
    , Tables(tables)
    , Cell(cell)
    , Walks(walks)
    , Previous(previous)
    , Shown(shown)
    , Coarse(coarse)
    , Receivers(receivers)
    , Outputs(outputs)
  {
  }

  void Initialize()
  {
    const std::size_t values =
      static_cast<std::size_t>(this->Tables.GetNumberOfPixels()) * Channels;
    this->Radiance.Local().assign(values, 0.0f);
    this->FaceRadiance.Local().assign(3 * values, 0.0f);
    this->MaxUpdate.Local() = 0.0;
    this->Steps.Local() = 0.0;
    this->Incident.Local() = SweepTally();
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    std::vector<float>& radiance = this->Radiance.Local();
    std::vector<float>& faceRadiance = this->FaceRadiance.Local();
    double& maxUpdate = this->MaxUpdate.Local();
    double& steps = this->Steps.Local();
    SweepTally& incident = this->Incident.Local();
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    const int pixels = this->Tables.GetNumberOfPixels();
    const double volume = this->TheMedium.GetVoxelVolume();
    RayResult<Channels> ray;
    CellUpdate update;
    for (vtkIdType r = begin; r < end; ++r)
    {
      const vtkIdType p = this->Receivers ? static_cast<vtkIdType>(this->Receivers[r]) : r;
      const std::array<int, 3> ijk = this->TheMedium.Coordinates(static_cast<std::size_t>(p));
      long raySteps = 0;
      const ThickChannels<Channels> thick = ThickChannelsOf<Channels>(
        this->TheMedium, static_cast<std::size_t>(p), this->Cell.GetOptions().ShadeAllFaces);
      for (int k = 0; k < pixels; ++k)
      {
        CompositeMultiLevelRay<Channels>(this->Tables, k, this->Walks[k], ijk, extent,
          static_cast<std::size_t>(p), this->TheMedium.Extinction.data(), this->Shown, this->Coarse,
          ray);
        raySteps += ray.Steps;
        for (int c = 0; c < Channels; ++c)
        {
          radiance[k * Channels + c] = ray.Radiance[c];
        }
        this->ShadeFaces(k, ijk, p, thick, ray, faceRadiance.data() + 3 * k * Channels, raySteps);
      }
      steps += static_cast<double>(raySteps);
      for (int c = 0; c < Channels; ++c)
      {
        const std::size_t n = static_cast<std::size_t>(p) * Channels + c;
        const CellMaterial material = { this->TheMedium.Extinction[n], this->TheMedium.Albedo[n],
          this->TheMedium.Emission[n], this->TheMedium.Anisotropy[n] };
        const float* previousFaces = this->Previous + p * FaceCount * Channels + c;
        CellModel::Gather gather;
        gather.Radiance = radiance.data() + c;
        gather.FaceRadiance = faceRadiance.data() + c;
        gather.Stride = Channels;
        this->Cell.Update(material, gather, update);
        for (int f = 0; f < FaceCount; ++f)
        {
          const float value = static_cast<float>(update.Faces[f]);
          const float old = previousFaces[f * Channels];
          if (value > 0.0f)
          {
            maxUpdate = std::max(maxUpdate, std::fabs(static_cast<double>(value) - old) / value);
          }
          this->Outputs.Faces[(p * FaceCount + f) * Channels + c] = value;
        }
        this->Outputs.Radiosity[n] = static_cast<float>(update.MeanRadiance);
        const float g = static_cast<float>(update.IncidentRadiation);
        incident.AddIncident(&this->Outputs.IncidentRadiation[n], &g, 1, volume);
        this->Outputs.IncidentRadiation[n] = g;
        this->Outputs.AbsorbedPowerDensity[n] = static_cast<float>(update.AbsorbedPower / volume);
        this->Outputs.Emitted[n] = update.EmittedPower;
        this->Outputs.Absorbed[n] = update.AbsorbedPower;
      }
    }
  }

  void Reduce()
  {
    this->SweepMaxUpdate = 0.0;
    this->SweepSteps = 0.0;
    this->SweepIncident = SweepTally();
    // Thread-local values outlive one vtkSMPTools::For: take them and reset them for the next
    // batch.
    for (double& value : this->MaxUpdate)
    {
      this->SweepMaxUpdate = std::max(this->SweepMaxUpdate, value);
      value = 0.0;
    }
    for (double& value : this->Steps)
    {
      this->SweepSteps += value;
      value = 0.0;
    }
    for (SweepTally& value : this->Incident)
    {
      this->SweepIncident.IncidentChange += value.IncidentChange;
      this->SweepIncident.Incident += value.Incident;
      value = SweepTally();
    }
  }

  double SweepMaxUpdate = 0.0;
  double SweepSteps = 0.0;
  SweepTally SweepIncident; ///< its IncidentChange and Incident

private:
  /**
   * The light entering each face of the receiver that faces pixel k (FaceSlots.h). The face the
   * pixel's ray leaves by sees what the ray gathered. In a thick receiver another face facing the
   * pixel first sees its neighbour: the light reaching it is what arrives at that neighbour's
   * centre along the pixel (the neighbour's own ray), through the neighbour's half chord, which
   * shows the neighbour's face that touches the receiver; a face on the grid's boundary receives
   * nothing (vacuum).
   */
  void ShadeFaces(int k, const std::array<int, 3>& ijk, vtkIdType p,
    const ThickChannels<Channels>& thick, const RayResult<Channels>& ray, float* faceRadiance,
    long& steps) const
  {
    const CubePixel& pixel = this->Tables.GetPixel(k);
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    const std::ptrdiff_t stride[3] = { 1, extent[0],
      static_cast<std::ptrdiff_t>(extent[0]) * extent[1] };
    for (int a = 0; a < 3; ++a)
    {
      float* slot = faceRadiance + a * Channels;
      const SlotLight light = SlotLightOf(pixel, a, thick.Any, ijk, extent);
      if (light == SlotLight::CentreRay)
      {
        std::copy(ray.Radiance, ray.Radiance + Channels, slot);
        continue;
      }
      if (light == SlotLight::Vacuum)
      {
        std::fill(slot, slot + Channels, 0.0f);
        continue;
      }
      const std::ptrdiff_t n = p + (pixel.Direction[a] > 0.0 ? 1 : -1) * stride[a];
      RayResult<Channels> beyond;
      CompositeMultiLevelRay<Channels>(this->Tables, k, this->Walks[k],
        NeighbourAlong(pixel, a, ijk), extent, static_cast<std::size_t>(n),
        this->TheMedium.Extinction.data(), this->Shown, this->Coarse, beyond);
      steps += beyond.Steps;
      const float* sigma = this->TheMedium.Extinction.data() + n * Channels;
      const float* shown = this->Shown + (n * FaceCount + pixel.SourceFace[a]) * Channels;
      const float halfChord = static_cast<float>(this->Tables.GetReceiverExit(k));
      for (int c = 0; c < Channels; ++c)
      {
        const float through = std::exp(-sigma[c] * halfChord);
        slot[c] = thick.Channel[c] ? shown[c] * (1.0f - through) + through * beyond.Radiance[c]
                                   : ray.Radiance[c];
      }
    }
  }

  const Medium& TheMedium;
  const CubeTables& Tables;
  const CellModel& Cell;
  const std::vector<PixelWalk>& Walks;
  const float* Previous;
  const float* Shown;
  const CoarseView Coarse;
  const std::size_t* Receivers; ///< null: receiver r is voxel r
  SweepOutputs& Outputs;
  vtkSMPThreadLocal<std::vector<float>> Radiance;
  vtkSMPThreadLocal<std::vector<float>> FaceRadiance;
  vtkSMPThreadLocal<double> MaxUpdate;
  vtkSMPThreadLocal<double> Steps;
  vtkSMPThreadLocal<SweepTally> Incident;
};

/// The CPU backend: receivers in batches of vtkSMPTools::For, each writing only its own outputs,
/// so that the results are the same for any number of threads.
template <int Channels>
class CpuSweep : public SweepOperator
{
public:
  explicit CpuSweep(const SweepContext& context)
    : Context(context)
    , Voxels(static_cast<vtkIdType>(context.TheMedium.GetNumberOfVoxels()))
  {
    for (const CubePixel& pixel : context.Tables.GetPixels())
    {
      this->Walks.push_back(MakePixelWalk(pixel, context.TheMedium.GetExtent()));
    }
    this->Outputs.Allocate(context.TheMedium.GetNumberOfVoxels(), Channels);
  }

  void LoadFaces(const std::vector<float>& faces) override
  {
    this->Input = faces;
    this->Context.Balance.Show(this->Input, this->Shown);
    if (this->Context.Pyramid)
    {
      this->Context.Pyramid->Show(this->Shown.data(), this->CoarseRadiance);
    }
  }
  void SetReceivers(const std::vector<std::size_t>& receivers) override
  {
    this->Receivers = receivers;
  }

  bool Sweep(const std::function<bool(double)>& progress, SweepTally& tally) override
  {
    SweepFunctor<Channels> functor(this->Context.TheMedium, this->Context.Tables,
      this->Context.Cell, this->Walks, this->Input.data(), this->Shown.data(),
      { this->Context.Pyramid, &this->CoarseRadiance },
      this->Receivers.empty() ? nullptr : this->Receivers.data(), this->Outputs);
    const vtkIdType count =
      this->Receivers.empty() ? this->Voxels : static_cast<vtkIdType>(this->Receivers.size());
    const vtkIdType batch = static_cast<vtkIdType>(
      ReceiverBatch(static_cast<std::size_t>(count), this->Context.Tables.GetNumberOfPixels()));
    tally = SweepTally();
    for (vtkIdType begin = 0; begin < count; begin += batch)
    {
      const vtkIdType end = std::min(count, begin + batch);
      vtkSMPTools::For(begin, end, functor);
      tally.VoxelSteps += functor.SweepSteps;
      tally.MaxUpdate = std::max(tally.MaxUpdate, functor.SweepMaxUpdate);
      tally.IncidentChange += functor.SweepIncident.IncidentChange;
      tally.Incident += functor.SweepIncident.Incident;
      if (progress && !progress(static_cast<double>(end) / count))
      {
        return false;
      }
    }
    return true;
  }

  void ChainFaces() override { this->LoadFaces(this->Outputs.Faces); }
  void StoreFaces(std::vector<float>& faces) override { faces = this->Outputs.Faces; }
  void StoreOutputs(SweepOutputs& outputs) override
  {
    outputs = this->Outputs;
    this->Context.Balance.EscapedPower(outputs.Faces, outputs.Escaped);
  }
  std::string GetDeviceDescription() const override
  {
    return "CPU, " + std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()) + " threads (" +
      vtkSMPTools::GetBackend() + ")";
  }

private:
  const SweepContext Context;
  const vtkIdType Voxels;
  std::vector<PixelWalk> Walks;
  std::vector<std::size_t> Receivers; ///< empty: every voxel
  std::vector<float> Input;
  std::vector<float> Shown; ///< Input as the gathers see it (TransportBalance)
  GatherPyramid::Radiance CoarseRadiance; ///< Shown as the coarse levels show it
  SweepOutputs Outputs;
};
} // namespace

std::size_t ReceiverBatch(std::size_t receivers, int pixels)
{
  constexpr std::size_t ReportsPerPass = 16;
  constexpr std::size_t FewestRays = std::size_t(1) << 14;
  constexpr std::size_t MostRays = std::size_t(1) << 18;
  const std::size_t rays = static_cast<std::size_t>(std::max(1, pixels));
  const std::size_t even = (receivers + ReportsPerPass - 1) / ReportsPerPass;
  return std::max<std::size_t>(1, std::min(std::max(even, FewestRays / rays), MostRays / rays));
}

std::unique_ptr<SweepOperator> MakeCpuSweep(const SweepContext& context)
{
  if (context.TheMedium.GetNumberOfChannels() == 3)
  {
    return std::unique_ptr<SweepOperator>(new CpuSweep<3>(context));
  }
  return std::unique_ptr<SweepOperator>(new CpuSweep<1>(context));
}

} // namespace globalcube
