// SPDX-License-Identifier: BSD-3-Clause
#include "TransportBalance.h"

#include "CellModel.h"
#include "CpuSweep.h"
#include "CubeTables.h"
#include "Distribution.h"
#include "FaceSlots.h"
#include "GatherPyramid.h"
#include "Medium.h"
#include "MultiLevelRay.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>

namespace globalcube
{
namespace
{
/**
 * The transpose of CellModel::Update's collided power over the gather of CpuSweep.cxx: for every
 * receiver, the weight with which its collided power depends on each face it gathers, added to
 * that face (Collection), and the escape cross-sections of its own faces (Escape). Each step of
 * the sweep's formulas has its mirror here:
 *
 *   collided = sum_k w_k sum_a share_a (P_u L_k + (1 - P_u) L_k,a),
 *   L_k      = sum_steps tau (1 - t) sum_b EntryShare_b S_q,SourceFace_b  (CompositeMultiLevelRay),
 *   L_k,a    = L_k | 0 (vacuum) | (1 - t_n) S_n,SourceFace_a + t_n L^n_k        (FaceSlots.h).
 *
 * The light leaving face f along pixel k escapes with the mirror of the same blend,
 * P_u T_k + (1 - P_u) T_k,a: the part born in the volume along the centre ray, the part leaving
 * at the face through the face's slot (T_k,a = T_k where the slot sees the centre ray, 1 through
 * the grid's boundary, t_n T^n_k past a neighbour). Beyond a multi-level gather's near field the
 * steps are coarse cells, whose radiances M_f get the weights, and GatherPyramid::ShowTransposed
 * passes those on to the voxels' faces.
 */
template <int Channels>
class BackwardGather
{
  /// What one thread at a time adds to: its collections of the voxels' faces and of the coarse
  /// levels' radiances, in quanta, and its receiver's pixel weights. There are as many lanes as
  /// threads ran at once in a batch, each zeroed once and summed once (TakeCollection).
  struct Lane
  {
    std::vector<std::int64_t> Collection;
    std::vector<std::vector<std::int64_t>> Coarse;
    std::vector<double> Weights;
  };

public:
  BackwardGather(const Medium& medium, const CubeTables& tables, const CellModel& cell,
    const GatherPyramid* pyramid, std::vector<double>& escape, std::vector<float>& work)
    : TheMedium(medium)
    , Tables(tables)
    , Cell(cell)
    , Pyramid(pyramid && pyramid->GetNumberOfLevels() > 0 ? pyramid : nullptr)
    , Escape(escape)
    , Work(work)
    , Total(escape.size(), 0)
  {
    for (int m = 1; this->Pyramid && m <= this->Pyramid->GetNumberOfLevels(); ++m)
    {
      this->CoarseTotal.emplace_back(
        this->Pyramid->GetLevel(m).GetNumberOfCells() * FaceCount * Channels, 0);
    }
    // The unit: 2^-58 of pi times a voxel's surface, the largest cross-section a voxel has
    // (Cauchy), about the resolution of a double there. A face's collection is about its own
    // cross-section (the corrections c_f are near 1, TransportCorrection), far below the 2^63
    // units = 32 pi S an int64 holds.
    const std::array<double, 3>& h = medium.GetSpacing();
    this->Quantum = M_PI * 2.0 * (h[0] * h[1] + h[1] * h[2] + h[2] * h[0]) / std::ldexp(1.0, 58);
    this->UnitsPerCrossSection = 1.0 / this->Quantum;
    for (const CubePixel& pixel : tables.GetPixels())
    {
      this->Walks.push_back(MakePixelWalk(pixel, medium.GetExtent()));
    }
  }

  /// The thread takes a free lane (the first time it runs in a batch).
  void Initialize()
  {
    const std::lock_guard<std::mutex> lock(this->LanesMutex);
    if (this->FreeLanes.empty())
    {
      std::unique_ptr<Lane> lane = std::make_unique<Lane>();
      lane->Collection.assign(this->Escape.size(), 0);
      for (const std::vector<std::int64_t>& level : this->CoarseTotal)
      {
        lane->Coarse.emplace_back(level.size(), 0);
      }
      lane->Weights.assign(
        static_cast<std::size_t>(this->Tables.GetNumberOfPixels()) * Channels, 0.0);
      this->FreeLanes.push_back(lane.get());
      this->Lanes.push_back(std::move(lane));
    }
    this->LaneOfThread.Local() = this->FreeLanes.back();
    this->FreeLanes.pop_back();
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    Lane& lane = *this->LaneOfThread.Local();
    std::vector<double>& weights = lane.Weights;
    const int pixels = this->Tables.GetNumberOfPixels();
    const bool shadeAll = this->Cell.GetOptions().ShadeAllFaces;
    for (vtkIdType p = begin; p < end; ++p)
    {
      const float* sigma = this->TheMedium.Extinction.data() + p * Channels;
      if (std::all_of(sigma, sigma + Channels, [](float s) { return s == 0.0f; }))
      {
        continue; // an empty voxel collects nothing and sends nothing
      }
      double uniformEscape[Channels];
      for (int c = 0; c < Channels; ++c)
      {
        const CellModel::PowerWeights power = this->Cell.GetPowerWeights(sigma[c]);
        uniformEscape[c] = power.UniformEscape;
        for (int k = 0; k < pixels; ++k)
        {
          weights[k * Channels + c] = power.PerPixel[k];
        }
      }
      const std::array<int, 3> ijk = this->TheMedium.Coordinates(static_cast<std::size_t>(p));
      const ThickChannels<Channels> thick =
        ThickChannelsOf<Channels>(this->TheMedium, static_cast<std::size_t>(p), shadeAll);
      std::size_t walked = 0;
      for (int k = 0; k < pixels; ++k)
      {
        this->Receive(static_cast<std::size_t>(p), ijk, k, weights.data() + k * Channels,
          uniformEscape, thick, lane, walked);
      }
      this->Work[p] = static_cast<float>(walked);
    }
  }

  /**
   * Every lane free again after a batch of receivers: every vtkSMPTools::For initialises its
   * threads afresh and may run on new ones, and a lane keeps its sums for the next batch's
   * threads.
   */
  void Reduce()
  {
    this->FreeLanes.clear();
    for (const std::unique_ptr<Lane>& lane : this->Lanes)
    {
      this->FreeLanes.push_back(lane.get());
    }
  }

  /// The collection cross-sections of every batch (of every process's, with @p processes).
  void TakeCollection(std::vector<double>& collection, const Distribution* processes)
  {
    for (const std::unique_ptr<Lane>& lane : this->Lanes)
    {
      for (std::size_t n = 0; n < lane->Collection.size(); ++n)
      {
        this->Total[n] += lane->Collection[n];
      }
      for (std::size_t m = 0; m < lane->Coarse.size(); ++m)
      {
        for (std::size_t n = 0; n < lane->Coarse[m].size(); ++n)
        {
          this->CoarseTotal[m][n] += lane->Coarse[m][n];
        }
      }
    }
    this->Lanes.clear();
    this->FreeLanes.clear();
    const auto toCrossSections = [this](const std::vector<std::int64_t>& quanta)
    {
      std::vector<double> crossSections(quanta.size());
      std::transform(quanta.begin(), quanta.end(), crossSections.begin(),
        [this](std::int64_t units) { return static_cast<double>(units) * this->Quantum; });
      return crossSections;
    };
    if (processes)
    {
      processes->AllReduceSum(this->Total);
      for (std::vector<std::int64_t>& level : this->CoarseTotal)
      {
        processes->AllReduceSum(level);
      }
    }
    collection = toCrossSections(this->Total);
    if (this->Pyramid)
    {
      std::vector<std::vector<double>> coarse;
      for (const std::vector<std::int64_t>& level : this->CoarseTotal)
      {
        coarse.push_back(toCrossSections(level));
      }
      this->Pyramid->ShowTransposed(coarse, collection);
    }
  }

private:
  /// Pixel @p k of receiver @p p, whose collided power weights it by @p weight per channel.
  void Receive(std::size_t p, const std::array<int, 3>& ijk, int k, const double* weight,
    const double* uniformEscape, const ThickChannels<Channels>& thick, Lane& lane,
    std::size_t& walked)
  {
    const CubePixel& pixel = this->Tables.GetPixel(k);
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    SlotLight light[3];
    double onRay[Channels];
    BackwardSlots<Channels>(pixel, thick, ijk, extent, weight, uniformEscape, light, onRay);
    float centre[Channels];
    this->ScatterRay(k, ijk, p, onRay, lane, centre, walked);

    const std::ptrdiff_t stride[3] = { 1, extent[0],
      static_cast<std::ptrdiff_t>(extent[0]) * extent[1] };
    const float halfChord = static_cast<float>(this->Tables.GetReceiverExit(k));
    for (int a = 0; a < 3; ++a)
    {
      const double share = pixel.FaceShare[a];
      if (share == 0.0)
      {
        continue;
      }
      float slot[Channels];
      std::copy(centre, centre + Channels, slot);
      if (light[a] == SlotLight::Vacuum)
      {
        std::fill(slot, slot + Channels, 1.0f);
      }
      else if (light[a] == SlotLight::Neighbour)
      {
        const std::size_t n = p + (pixel.Direction[a] > 0.0 ? 1 : -1) * stride[a];
        const float* sigma = this->TheMedium.Extinction.data() + n * Channels;
        float through[Channels];
        double onNeighbourRay[Channels];
        for (int c = 0; c < Channels; ++c)
        {
          through[c] = std::exp(-sigma[c] * halfChord);
          const double faceWeight =
            thick.Channel[c] ? weight[c] * share * (1.0 - uniformEscape[c]) : 0.0;
          onNeighbourRay[c] = faceWeight * through[c];
          lane.Collection[(n * FaceCount + pixel.SourceFace[a]) * Channels + c] +=
            this->Quanta(faceWeight * (1.0 - through[c]));
        }
        float beyond[Channels];
        this->ScatterRay(k, NeighbourAlong(pixel, a, ijk), n, onNeighbourRay, lane, beyond, walked);
        for (int c = 0; c < Channels; ++c)
        {
          slot[c] = thick.Channel[c] ? through[c] * beyond[c] : centre[c];
        }
      }
      for (int c = 0; c < Channels; ++c)
      {
        this->Escape[(p * FaceCount + pixel.ReceivingFace[a]) * Channels + c] +=
          weight[c] * share * (uniformEscape[c] * centre[c] + (1.0 - uniformEscape[c]) * slot[c]);
      }
    }
  }

  /**
   * The ray of pixel @p k from voxel @p ijk (index @p start), which a collided power weights by
   * @p weight: every face it composites gets its share of that weight. @p transmittance is the
   * ray's transmittance to the boundary. @p walked counts the ray and its steps.
   */
  void ScatterRay(int k, const std::array<int, 3>& ijk, std::size_t start, const double* weight,
    Lane& lane, float* transmittance, std::size_t& walked)
  {
    ++walked;
    const CubePixel& pixel = this->Tables.GetPixel(k);
    const float* extinction = this->TheMedium.Extinction.data();
    const std::size_t voxels = this->TheMedium.GetNumberOfVoxels();
    const float cellShare[3] = { static_cast<float>(pixel.FaceShare[0]),
      static_cast<float>(pixel.FaceShare[1]), static_cast<float>(pixel.FaceShare[2]) };
    std::vector<std::int64_t>& collection = lane.Collection;
    std::vector<std::vector<std::int64_t>>& coarse = lane.Coarse;
    for (int c = 0; c < Channels; ++c)
    {
      transmittance[c] = 1.0f;
    }
    WalkLevels(
      this->Tables, k, this->Walks[k], ijk, this->TheMedium.GetExtent(), start, this->Pyramid,
      [&](std::ptrdiff_t q, float chord, const std::array<float, 3>& share)
      {
        ++walked;
        bool blocked = true;
        for (int c = 0; c < Channels; ++c)
        {
          const float through = ExpNegative(extinction[q * Channels + c] * chord);
          const double composited = weight[c] * transmittance[c] * (1.0f - through);
          for (int b = 0; b < 3; ++b)
          {
            if (share[b] != 0.0f)
            {
              collection[(q * FaceCount + pixel.SourceFace[b]) * Channels + c] +=
                this->Quanta(composited * share[b]);
            }
          }
          transmittance[c] *= through;
          blocked = blocked && transmittance[c] == 0.0f;
        }
        return !blocked;
      },
      [&](int m, std::ptrdiff_t cell, float chord)
      {
        ++walked;
        const float* kappa = this->Pyramid->GetLevel(m).Depth.data() + cell * 3 * Channels;
        std::int64_t* sums = coarse[static_cast<std::size_t>(m - 1)].data() +
          static_cast<std::size_t>(cell) * FaceCount * Channels;
        bool blocked = true;
        for (int c = 0; c < Channels; ++c)
        {
          float depth = 0.0f;
          for (int a = 0; a < 3; ++a)
          {
            depth += cellShare[a] != 0.0f ? cellShare[a] * kappa[a * Channels + c] : 0.0f;
          }
          const float through = ExpNegative(depth * chord);
          const double composited = weight[c] * transmittance[c] * (1.0f - through);
          for (int a = 0; a < 3; ++a)
          {
            if (cellShare[a] != 0.0f)
            {
              sums[pixel.SourceFace[a] * Channels + c] += this->Quanta(composited * cellShare[a]);
            }
          }
          transmittance[c] *= through;
          blocked = blocked && transmittance[c] == 0.0f;
        }
        return !blocked;
      },
      [&](std::ptrdiff_t q)
      { FetchForWriting(collection.data(), q, voxels, FaceCount * Channels); });
  }

  /**
   * A non-negative cross-section in fixed point: integer sums do not depend on the order of
   * their terms, so the result is the same for any number of threads and any partition of the
   * receivers among them.
   */
  std::int64_t Quanta(double crossSection) const
  {
    return static_cast<std::int64_t>(crossSection * this->UnitsPerCrossSection + 0.5);
  }

  const Medium& TheMedium;
  const CubeTables& Tables;
  const CellModel& Cell;
  const GatherPyramid* Pyramid; ///< null: the gather is single-level
  std::vector<double>& Escape;
  std::vector<float>& Work;
  std::vector<PixelWalk> Walks;
  double Quantum = 0.0; ///< the cross-section of one fixed-point unit
  double UnitsPerCrossSection = 0.0;
  std::vector<std::int64_t> Total; ///< the collections of every lane, in quanta
  /// The same of the coarse levels' radiances (index m - 1).
  std::vector<std::vector<std::int64_t>> CoarseTotal;
  std::vector<std::unique_ptr<Lane>> Lanes;
  std::vector<Lane*> FreeLanes;
  std::mutex LanesMutex;
  vtkSMPThreadLocal<Lane*> LaneOfThread;
};

template <int Channels>
bool Backwards(const Medium& medium, const CubeTables& tables, const CellModel& cell,
  const GatherPyramid* pyramid, std::vector<double>& collection, std::vector<double>& escape,
  std::vector<float>& work, const BalanceProgress& progress, const Distribution* processes)
{
  const std::size_t voxels = medium.GetNumberOfVoxels();
  escape.assign(voxels * FaceCount * Channels, 0.0);
  work.assign(voxels, 0.0f);
  BackwardGather<Channels> backward(medium, tables, cell, pyramid, escape, work);
  const std::pair<std::size_t, std::size_t> own = OwnShare(processes, voxels);
  const std::size_t receivers = own.second - own.first;
  const std::size_t batch = ReceiverBatch(receivers, tables.GetNumberOfPixels());
  for (std::size_t begin = own.first; begin < own.second; begin += batch)
  {
    const std::size_t end = std::min(own.second, begin + batch);
    vtkSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end), backward);
    if (progress && !progress(static_cast<double>(end - own.first) / receivers))
    {
      return false;
    }
  }
  backward.TakeCollection(collection, processes);
  // A receiver's escape cross-sections and its work are its own.
  GatherShares(processes, voxels, FaceCount * Channels, escape);
  GatherShares(processes, voxels, 1, work);
  // An empty voxel, which the pass skips, gathers like the others.
  double total = 0.0;
  std::size_t walked = 0;
  for (float receiver : work)
  {
    total += receiver;
    walked += receiver > 0.0f ? 1 : 0;
  }
  const float mean = walked > 0 ? static_cast<float>(total / walked) : 1.0f;
  std::replace(work.begin(), work.end(), 0.0f, mean);
  return true;
}
} // namespace

void TransportBalance::Show(const std::vector<float>& faces, std::vector<float>& shown) const
{
  shown.resize(faces.size());
  const std::size_t channels = static_cast<std::size_t>(this->Channels);
  for (std::size_t n = 0; n < faces.size(); n += FaceCount * channels)
  {
    for (std::size_t c = 0; c < channels; ++c)
    {
      const std::size_t first = n + c;
      double mean = 0.0;
      for (int f = 0; f < FaceCount; ++f)
      {
        mean +=
          static_cast<double>(this->MeanWeight[first + f * channels]) * faces[first + f * channels];
      }
      for (int f = 0; f < FaceCount; ++f)
      {
        const std::size_t m = first + f * channels;
        shown[m] = static_cast<float>(this->Correction[m] * faces[m] + this->Coupling[m] * mean);
      }
    }
  }
}

void TransportBalance::EscapedPower(
  const std::vector<float>& faces, std::vector<double>& escaped) const
{
  std::vector<float> shown;
  this->Show(faces, shown);
  const std::size_t channels = static_cast<std::size_t>(this->Channels);
  escaped.assign(faces.size() / FaceCount, 0.0);
  for (std::size_t n = 0; n < faces.size(); ++n)
  {
    // n = (voxel * FaceCount + face) * channels + channel.
    escaped[n / (FaceCount * channels) * channels + n % channels] +=
      static_cast<double>(this->Escape[n]) * shown[n];
  }
}

bool GatherBackwards(const Medium& medium, const CubeTables& tables, const CellModel& cell,
  std::vector<double>& collection, std::vector<double>& escape, const BalanceProgress& progress,
  const Distribution* processes, std::vector<float>* work, const GatherPyramid* pyramid)
{
  std::vector<float> unused;
  std::vector<float>& walked = work ? *work : unused;
  if (medium.GetNumberOfChannels() == 3)
  {
    return Backwards<3>(
      medium, tables, cell, pyramid, collection, escape, walked, progress, processes);
  }
  return Backwards<1>(
    medium, tables, cell, pyramid, collection, escape, walked, progress, processes);
}

TransportBalance BalanceTransport(const Medium& medium, const CubeTables& tables,
  const CellModel& cell, const GatherPyramid* pyramid)
{
  TransportBalance balance;
  BalanceTransport(medium, tables, cell, BalanceProgress(), balance, nullptr, pyramid);
  return balance;
}

bool BalanceTransport(const Medium& medium, const CubeTables& tables, const CellModel& cell,
  const BalanceProgress& progress, TransportBalance& balance, const Distribution* processes,
  const GatherPyramid* pyramid)
{
  std::vector<double> collection;
  std::vector<double> escape;
  std::vector<float> work;
  if (!GatherBackwards(
        medium, tables, cell, collection, escape, progress, processes, &work, pyramid))
  {
    return false;
  }
  const int channels = medium.GetNumberOfChannels();
  balance = TransportBalance();
  balance.GatherWork = std::move(work);
  balance.Channels = channels;
  balance.Correction.assign(escape.size(), 1.0f);
  balance.Coupling.assign(escape.size(), 0.0f);
  balance.MeanWeight.assign(escape.size(), 0.0f);
  balance.Escape.assign(escape.begin(), escape.end());
  bool any = false;
  const auto record = [&](double correction)
  {
    balance.SmallestCorrection =
      any ? std::min(balance.SmallestCorrection, correction) : correction;
    balance.LargestCorrection = any ? std::max(balance.LargestCorrection, correction) : correction;
    any = true;
  };
  for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
  {
    for (int c = 0; c < channels; ++c)
    {
      const float sigma = medium.Extinction[v * channels + c];
      const CellModel::PowerWeights power = cell.GetPowerWeights(sigma);
      const auto at = [&](int f) { return (v * FaceCount + f) * channels + c; };
      double sent = 0.0;
      double seen = 0.0;
      for (int f = 0; f < FaceCount; ++f)
      {
        const double face = collection[at(f)] + escape[at(f)];
        sent += power.PerFace[f];
        seen += face;
        if (power.PerFace[f] > 0.0 && face > 0.0)
        {
          balance.Correction[at(f)] = static_cast<float>(power.PerFace[f] / face);
        }
      }
      if (!(sent > 0.0 && seen > 0.0))
      {
        continue; // empty: sends nothing, shows nothing
      }
      const double whole = sent / seen;
      // How much of the voxel's mean face is corrected as a whole (the faces' departures from it
      // are corrected face by face; any share keeps the balance exact). As much as keeps every
      // face the cell model can produce non-negative: with isotropic scattering a face is at
      // least P_u times the mean (S_f = Q e + R (P_u cbar + (1 - P_u) c_f), cbar the mean of the
      // c_f). Opaque voxels (P_u = 0) and anisotropic ones are corrected face by face.
      double shared = medium.Anisotropy[v * channels + c] == 0.0f && !std::isinf(sigma) ? 1.0 : 0.0;
      for (int f = 0; f < FaceCount; ++f)
      {
        const double excess = balance.Correction[at(f)] - whole;
        if (excess > 0.0)
        {
          shared = std::min(shared, balance.Correction[at(f)] * power.UniformEscape / excess);
        }
      }
      for (int f = 0; f < FaceCount; ++f)
      {
        balance.Coupling[at(f)] = static_cast<float>(shared * (whole - balance.Correction[at(f)]));
        balance.MeanWeight[at(f)] = static_cast<float>(power.PerFace[f] / sent);
      }
      if (std::isinf(sigma))
      {
        for (int f = 0; f < FaceCount; ++f)
        {
          if (power.PerFace[f] > 0.0)
          {
            record(balance.Correction[at(f)]);
          }
        }
      }
      else
      {
        record(whole);
      }
    }
  }
  return true;
}

std::size_t EstimateTransportBalanceMemory(std::size_t faceValues, std::size_t threads)
{
  return faceValues * ((threads + 2) * sizeof(double) + 2 * sizeof(float));
}

} // namespace globalcube
