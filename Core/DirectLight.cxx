// SPDX-License-Identifier: BSD-3-Clause
#include "DirectLight.h"

#include "CellModel.h"
#include "CubeTables.h"
#include "FaceSlots.h"
#include "Medium.h"
#include "SweepOperator.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>

namespace globalcube
{
namespace
{
using Clock = std::chrono::steady_clock;
using Point = std::array<double, 3>;

/// Optical depth per channel of a segment; Blocked where it crosses an opaque voxel.
struct Transmission
{
  std::array<double, 3> Depth{};
  /// The extinction of the last voxel counted (the one before the skipped voxel of the end).
  std::array<double, 3> LastExtinction{};
  bool Blocked = false;
};

/// Optical depths beyond which the direct light is dropped (exp(-50) of the source).
constexpr double NegligibleDepth = 50.0;

/// The voxel index along axis @p a of the point at @p x (clamped to the grid).
int CellOf(double x, double spacing, int extent)
{
  return std::clamp(static_cast<int>(std::floor(x / spacing)), 0, extent - 1);
}

/**
 * The optical depth from @p from to @p to through the voxels between them (Amanatides-Woo), not
 * counting the voxel of @p from and, with @p skipLast, the voxel of @p to: their own chords are the
 * business of the receiver's cell model and of the emitter's radiance.
 */
Transmission Transmit(const Medium& medium, const Point& from, const Point& to, bool skipLast)
{
  const std::array<int, 3>& extent = medium.GetExtent();
  const std::array<double, 3>& h = medium.GetSpacing();
  const int channels = medium.GetNumberOfChannels();
  std::array<int, 3> cell{};
  std::array<int, 3> last{};
  std::array<int, 3> step{};
  std::array<double, 3> next{};
  std::array<double, 3> delta{};
  Point d{};
  double length = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    d[a] = to[a] - from[a];
    length += d[a] * d[a];
    cell[a] = CellOf(from[a], h[a], extent[a]);
    last[a] = CellOf(to[a], h[a], extent[a]);
  }
  length = std::sqrt(length);
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] > 0.0)
    {
      step[a] = 1;
      next[a] = ((cell[a] + 1) * h[a] - from[a]) / d[a];
      delta[a] = h[a] / d[a];
    }
    else if (d[a] < 0.0)
    {
      step[a] = -1;
      next[a] = (cell[a] * h[a] - from[a]) / d[a];
      delta[a] = -h[a] / d[a];
    }
    else
    {
      step[a] = 0;
      next[a] = std::numeric_limits<double>::infinity();
      delta[a] = 0.0;
    }
  }
  Transmission result;
  double t = 0.0;
  bool first = true;
  while (true)
  {
    const int a = next[0] <= next[1] ? (next[0] <= next[2] ? 0 : 2) : (next[1] <= next[2] ? 1 : 2);
    const double end = std::min(next[a], 1.0);
    const bool atLast = cell == last;
    const double chord = (end - t) * length;
    if (!first && !(atLast && skipLast) && chord > 0.0)
    {
      const std::size_t voxel = medium.Index(cell[0], cell[1], cell[2]);
      double deepest = 0.0;
      for (int c = 0; c < channels; ++c)
      {
        const double sigma = medium.Extinction[voxel * channels + c];
        if (std::isinf(sigma))
        {
          result.Blocked = true;
          return result;
        }
        result.Depth[c] += sigma * chord;
        result.LastExtinction[c] = sigma;
        deepest = std::min(deepest == 0.0 ? result.Depth[c] : deepest, result.Depth[c]);
      }
      if (deepest > NegligibleDepth)
      {
        result.Blocked = true;
        return result;
      }
    }
    if (atLast || next[a] >= 1.0)
    {
      return result;
    }
    first = false;
    t = next[a];
    cell[a] += step[a];
    next[a] += delta[a];
    if (cell[a] < 0 || cell[a] >= extent[a])
    {
      return result;
    }
  }
}

/// The pixel of @p tables whose ray from a voxel's centre points along @p direction (unit).
int PixelAlong(const CubeTables& tables, const Point& direction)
{
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::fabs(direction[a]) > std::fabs(direction[axis]))
    {
      axis = a;
    }
  }
  const int R = tables.GetResolution();
  const double along = std::fabs(direction[axis]);
  const auto index = [&](int a)
  { return std::clamp(static_cast<int>((direction[a] / along + 1.0) * 0.5 * R), 0, R - 1); };
  const int i = index((axis + 1) % 3);
  const int j = index((axis + 2) % 3);
  const int side = direction[axis] > 0.0 ? 1 : 0;
  return ((2 * axis + side) * R + j) * R + i;
}

Point CentreOf(const std::array<int, 3>& ijk, const std::array<double, 3>& h)
{
  return { (ijk[0] + 0.5) * h[0], (ijk[1] + 0.5) * h[1], (ijk[2] + 0.5) * h[2] };
}

/// Fixed-point sums, so that the power collected per cluster does not depend on the threads.
class FixedPointSums
{
public:
  FixedPointSums(std::size_t count, double largest)
    : Sums(count)
    , Scale(largest > 0.0 ? std::ldexp(1.0, 56) / largest : 1.0)
  {
    for (std::atomic<std::int64_t>& sum : this->Sums)
    {
      sum.store(0, std::memory_order_relaxed);
    }
  }
  void Add(std::size_t n, double value)
  {
    this->Sums[n].fetch_add(std::llround(value * this->Scale), std::memory_order_relaxed);
  }
  double Get(std::size_t n) const
  {
    return static_cast<double>(this->Sums[n].load(std::memory_order_relaxed)) / this->Scale;
  }

private:
  std::vector<std::atomic<std::int64_t>> Sums;
  const double Scale;
};
} // namespace

/**
 * The light of the emitter tree at a range of receivers: with Collected set, the power every
 * cluster delivers (the first pass); else the pixel radiances and the cell updates (the second).
 */
class DirectLight::ReceiverPass
{
public:
  ReceiverPass(DirectLight& light, FixedPointSums* collected)
    : Light(light)
    , TheMedium(light.Emitting)
    , Channels(light.Emitting.GetNumberOfChannels())
    , Collected(collected)
    , Rays(0.0)
  {
  }

  /// The pixel buffers of a thread, once: a pass runs in batches, and each receiver leaves them 0.
  void Initialize()
  {
    const std::size_t values =
      static_cast<std::size_t>(this->Light.Tables.GetNumberOfPixels()) * this->Channels;
    if (this->Radiance.Local().size() != values)
    {
      this->Radiance.Local().assign(values, 0.0f);
      this->FaceRadiance.Local().assign(3 * values, 0.0f);
    }
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType p = begin; p < end; ++p)
    {
      this->Receive(static_cast<std::size_t>(p));
    }
  }

  void Reduce() {}

  double CountRays()
  {
    double rays = 0.0;
    for (double local : this->Rays)
    {
      rays += local;
    }
    return rays;
  }

private:
  /// What one receiver needs per channel, fixed before it meets the clusters.
  struct Receiver
  {
    std::size_t Voxel;
    std::array<int, 3> Index;
    Point Centre;
    ThickChannels<3> Thick;
    std::array<double, 3> Extinction;
    std::array<double, 3> UniformEscape;
  };

  void Receive(std::size_t p)
  {
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    Receiver receiver;
    receiver.Voxel = p;
    receiver.Index = { static_cast<int>(p % extent[0]), static_cast<int>((p / extent[0]) % extent[1]),
      static_cast<int>(p / (static_cast<std::size_t>(extent[0]) * extent[1])) };
    receiver.Centre = CentreOf(receiver.Index, this->TheMedium.GetSpacing());
    receiver.Thick = this->ThickOf(p);
    for (int c = 0; c < this->Channels; ++c)
    {
      receiver.Extinction[c] = this->TheMedium.Extinction[p * this->Channels + c];
      receiver.UniformEscape[c] =
        this->Collected ? this->Light.Cell.UniformEscapeProbability(receiver.Extinction[c]) : 0.0;
    }
    std::vector<int>& touched = this->Touched.Local();
    touched.clear();
    int stack[128];
    int depth = 0;
    stack[depth++] = 0;
    while (depth > 0)
    {
      const int n = stack[--depth];
      const Cluster& node = this->Light.Nodes[n];
      if (node.Children[0] < 0)
      {
        if (this->Light.Emitters[node.Begin].Voxel != p)
        {
          this->VisitEmitter(receiver, n, touched);
        }
      }
      else if (this->Accepts(receiver, node))
      {
        this->AddSample(receiver, n, node.Centre, Sample::Cluster, 1.0, touched);
      }
      else
      {
        stack[depth++] = node.Children[1];
        stack[depth++] = node.Children[0];
      }
    }
    if (!this->Collected)
    {
      this->Update(receiver, touched);
    }
  }

  ThickChannels<3> ThickOf(std::size_t p) const
  {
    ThickChannels<3> thick{};
    if (this->Channels == 1)
    {
      const ThickChannels<1> one =
        ThickChannelsOf<1>(this->TheMedium, p, this->Light.Cell.GetOptions().ShadeAllFaces);
      thick.Channel[0] = one.Channel[0];
      thick.Any = one.Any;
      return thick;
    }
    return ThickChannelsOf<3>(this->TheMedium, p, this->Light.Cell.GetOptions().ShadeAllFaces);
  }

  /// Whether @p node is small enough, seen from the receiver, to stand for its emitters.
  bool Accepts(const Receiver& receiver, const Cluster& node) const
  {
    const std::array<double, 3>& h = this->TheMedium.GetSpacing();
    double gap = 0.0;
    double size = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double lower = node.Lower[a] * h[a];
      const double upper = (node.Upper[a] + 1) * h[a];
      const double x = receiver.Centre[a];
      const double outside = x < lower ? lower - x : (x > upper ? x - upper : 0.0);
      gap += outside * outside;
      size += (upper - lower) * (upper - lower);
    }
    return size < this->Light.Settings.OpeningAngle * this->Light.Settings.OpeningAngle * gap;
  }

  /// A single emitter: one sample at its centre, or sub-voxel samples next to the receiver.
  void VisitEmitter(const Receiver& receiver, int n, std::vector<int>& touched)
  {
    const Emitter& emitter = this->Light.Emitters[this->Light.Nodes[n].Begin];
    int distance = 0;
    for (int a = 0; a < 3; ++a)
    {
      distance = std::max(distance, std::abs(emitter.Index[a] - receiver.Index[a]));
    }
    const std::array<double, 3>& h = this->TheMedium.GetSpacing();
    const int nearField = this->Light.Settings.NearField;
    if (distance > nearField)
    {
      this->AddSample(receiver, n, CentreOf(emitter.Index, h), Sample::Emitter, 1.0, touched);
      return;
    }
    const int split = 1 << (nearField - distance + 1);
    const double share = 1.0 / (static_cast<double>(split) * split * split);
    for (int k = 0; k < split; ++k)
    {
      for (int j = 0; j < split; ++j)
      {
        for (int i = 0; i < split; ++i)
        {
          const Point at = { (emitter.Index[0] + (i + 0.5) / split) * h[0],
            (emitter.Index[1] + (j + 0.5) / split) * h[1],
            (emitter.Index[2] + (k + 0.5) / split) * h[2] };
          this->AddSample(receiver, n, at, Sample::EmitterPart, share, touched);
        }
      }
    }
  }

  /// What a sample of node n stands for.
  enum class Sample
  {
    /// a cluster: its power, sent isotropically from its centre
    Cluster,
    /// a single emitter seen from afar: its radiance times its collision cross-section towards
    /// the receiver, from its centre
    Emitter,
    /// a point of an emitter next to the receiver: its share of the volume emission, attenuated
    /// from the point on (opaque emitters: as Emitter)
    EmitterPart
  };

  /// The intensity towards the receiver per channel of a sample of node @p n, and the optical
  /// depth of the path to it.
  bool Intensity(const Receiver& receiver, int n, const Point& at, const Point& direction,
    Sample kind, double share, std::array<double, 3>& intensity, Transmission& path) const
  {
    const Cluster& node = this->Light.Nodes[n];
    const Emitter& emitter = this->Light.Emitters[node.Begin];
    if (kind == Sample::Cluster)
    {
      path = Transmit(this->TheMedium, receiver.Centre, at, true);
      for (int c = 0; c < this->Channels; ++c)
      {
        intensity[c] = node.Power[c] / (4.0 * M_PI);
      }
      return !path.Blocked;
    }
    bool opaque = false;
    for (int c = 0; c < this->Channels; ++c)
    {
      opaque = opaque || std::isinf(this->TheMedium.Extinction[emitter.Voxel * this->Channels + c]);
    }
    if (kind == Sample::EmitterPart && !opaque)
    {
      path = Transmit(this->TheMedium, receiver.Centre, at, false);
      for (int c = 0; c < this->Channels; ++c)
      {
        const double sigma = this->TheMedium.Extinction[emitter.Voxel * this->Channels + c];
        intensity[c] = emitter.Power[c] > 0.0
          ? share * emitter.Radiance[c] * sigma * this->TheMedium.GetVoxelVolume()
          : 0.0;
      }
      return !path.Blocked;
    }
    // The emitter's light leaves it from a point a mean distance <l> = <s^2> / (2 <s>) from its
    // exit along the direction, not from its centre: the path outside it is longer than the
    // segment from its centre's exit by the difference, in the voxel next to it.
    path = Transmit(this->TheMedium, receiver.Centre, at, true);
    if (path.Blocked)
    {
      return false;
    }
    const CubeTables& tables = this->Light.Tables;
    const CubePixel& emitting =
      tables.GetPixel(PixelAlong(tables, { -direction[0], -direction[1], -direction[2] }));
    const std::array<double, 3>& h = this->TheMedium.GetSpacing();
    double centreExit = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      if (direction[a] != 0.0)
      {
        centreExit = std::min(centreExit, 0.5 * h[a] / std::fabs(direction[a]));
      }
    }
    double secondMoment = 0.0;
    for (int j = 0; j < 3; ++j)
    {
      secondMoment += emitting.ChordWeight[j] * emitting.ChordNode[j] * emitting.ChordNode[j];
    }
    const double meanExit = secondMoment / (2.0 * emitting.MeanChord);
    for (int c = 0; c < this->Channels; ++c)
    {
      const double sigma = this->TheMedium.Extinction[emitter.Voxel * this->Channels + c];
      path.Depth[c] += path.LastExtinction[c] * std::max(0.0, centreExit - meanExit);
      intensity[c] = emitter.Power[c] > 0.0
        ? share * emitter.Radiance[c] * CellModel::CollisionCrossSection(sigma, emitting)
        : 0.0;
    }
    return true;
  }

  /// The light of a sample of node @p n at @p at (Intensity) into the receiver's pixel that
  /// looks at it, and into the faces that pixel's light enters.
  void AddSample(const Receiver& receiver, int n, const Point& at, Sample kind, double share,
    std::vector<int>& touched)
  {
    Point direction{};
    double distance2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      direction[a] = at[a] - receiver.Centre[a];
      distance2 += direction[a] * direction[a];
    }
    const double distance = std::sqrt(distance2);
    for (double& x : direction)
    {
      x /= distance;
    }
    ++this->Rays.Local();
    std::array<double, 3> intensity{};
    Transmission path;
    if (!this->Intensity(receiver, n, at, direction, kind, share, intensity, path))
    {
      return;
    }
    const long long voxel =
      kind == Sample::Cluster ? -1 : static_cast<long long>(this->Light.Emitters[this->Light.Nodes[n].Begin].Voxel);
    const CubeTables& tables = this->Light.Tables;
    const int k = PixelAlong(tables, direction);
    const CubePixel& pixel = tables.GetPixel(k);
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    std::array<float, 3> slot{};
    for (int c = 0; c < this->Channels; ++c)
    {
      // Irradiance-like: the intensity towards the receiver over the squared distance.
      const double arriving = intensity[c] * std::exp(-path.Depth[c]) / distance2 *
        (this->Collected ? 1.0 : this->Light.NodeScale[n][c]);
      if (!(arriving > 0.0))
      {
        continue;
      }
      double entering = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        double factor = 1.0;
        switch (SlotLightOf(pixel, a, receiver.Thick.Channel[c], receiver.Index, extent))
        {
          case SlotLight::CentreRay:
            break;
          case SlotLight::Vacuum:
            factor = 0.0;
            break;
          case SlotLight::Neighbour:
          {
            const std::array<int, 3> m = NeighbourAlong(pixel, a, receiver.Index);
            const std::size_t neighbour = this->TheMedium.Index(m[0], m[1], m[2]);
            const double sigma = this->TheMedium.Extinction[neighbour * this->Channels + c];
            factor = static_cast<long long>(neighbour) == voxel ? 1.0
              : std::isinf(sigma)                              ? 0.0
                : std::exp(-sigma * tables.GetReceiverExit(k));
            break;
          }
        }
        slot[a] = static_cast<float>(factor);
        entering += pixel.FaceShare[a] *
          (receiver.UniformEscape[c] + (1.0 - receiver.UniformEscape[c]) * factor);
      }
      if (this->Collected)
      {
        this->Collected->Add(static_cast<std::size_t>(n) * 3 + c,
          arriving * CellModel::CollisionCrossSection(receiver.Extinction[c], pixel) * entering);
        continue;
      }
      std::vector<float>& radiance = this->Radiance.Local();
      std::vector<float>& faceRadiance = this->FaceRadiance.Local();
      const float value = static_cast<float>(arriving / pixel.SolidAngle);
      if (radiance[k * this->Channels + c] == 0.0f)
      {
        touched.push_back(k * this->Channels + c);
      }
      radiance[k * this->Channels + c] += value;
      for (int a = 0; a < 3; ++a)
      {
        faceRadiance[(3 * k + a) * this->Channels + c] += value * slot[a];
      }
    }
  }

  /// The receiver's cell model from the direct light: b, and its share of the outputs.
  void Update(const Receiver& receiver, std::vector<int>& touched)
  {
    std::vector<float>& radiance = this->Radiance.Local();
    std::vector<float>& faceRadiance = this->FaceRadiance.Local();
    const Medium& medium = this->TheMedium;
    const std::size_t p = receiver.Voxel;
    const bool lit = !touched.empty();
    for (int c = 0; c < this->Channels; ++c)
    {
      const std::size_t n = p * this->Channels + c;
      CellUpdate direct{};
      if (lit)
      {
        CellModel::Gather gather;
        gather.Radiance = radiance.data() + c;
        gather.FaceRadiance = faceRadiance.data() + c;
        gather.Stride = this->Channels;
        this->Light.Cell.Update(
          { medium.Extinction[n], medium.Albedo[n], 0.0, medium.Anisotropy[n] }, gather, direct);
      }
      CellUpdate own{};
      if (medium.Emission[n] != 0.0f)
      {
        this->Light.Cell.Update({ medium.Extinction[n], medium.Albedo[n], medium.Emission[n],
                                  medium.Anisotropy[n] },
          CellModel::Gather(), own);
      }
      for (int f = 0; f < FaceCount; ++f)
      {
        const std::size_t face = (p * FaceCount + f) * this->Channels + c;
        this->Light.SourceFaces[face] = static_cast<float>(direct.Faces[f]);
        this->Light.EmitterFaces[face] = static_cast<float>(own.Faces[f]);
      }
      this->Light.Radiosity[n] = static_cast<float>(direct.MeanRadiance + own.MeanRadiance);
      this->Light.IncidentRadiation[n] =
        static_cast<float>(direct.IncidentRadiation + own.IncidentRadiation);
      this->Light.AbsorbedPower[n] = direct.AbsorbedPower + own.AbsorbedPower;
      this->Light.EmittedPower[n] = own.EmittedPower;
    }
    for (int entry : touched)
    {
      radiance[entry] = 0.0f;
      const int k = entry / this->Channels;
      const int c = entry % this->Channels;
      for (int a = 0; a < 3; ++a)
      {
        faceRadiance[(3 * k + a) * this->Channels + c] = 0.0f;
      }
    }
    touched.clear();
  }

  DirectLight& Light;
  const Medium& TheMedium;
  const int Channels;
  FixedPointSums* Collected;
  vtkSMPThreadLocal<std::vector<float>> Radiance;
  vtkSMPThreadLocal<std::vector<float>> FaceRadiance;
  vtkSMPThreadLocal<std::vector<int>> Touched;
  vtkSMPThreadLocal<double> Rays;
};

DirectLight::DirectLight(const Medium& emitting, const CubeTables& tables, const CellModel& cell)
  : DirectLight(emitting, tables, cell, Options())
{
}

DirectLight::DirectLight(
  const Medium& emitting, const CubeTables& tables, const CellModel& cell, const Options& options)
  : Emitting(emitting)
  , Tables(tables)
  , Cell(cell)
  , Settings(options)
{
}

std::size_t DirectLight::EstimateMemory(const Medium& medium)
{
  const std::size_t values = medium.GetNumberOfVoxels() * medium.GetNumberOfChannels();
  return values * (2 * FaceCount * sizeof(float) + 2 * sizeof(float) + 3 * sizeof(double));
}

int DirectLight::BuildNode(std::size_t begin, std::size_t end)
{
  const std::array<double, 3>& h = this->Emitting.GetSpacing();
  Cluster node{};
  node.Begin = begin;
  node.End = end;
  node.Lower = this->Emitters[begin].Index;
  node.Upper = node.Lower;
  node.Children = { -1, -1 };
  double weight = 0.0;
  for (std::size_t e = begin; e < end; ++e)
  {
    const Emitter& emitter = this->Emitters[e];
    double total = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      node.Power[c] += emitter.Power[c];
      total += emitter.Power[c];
    }
    const Point centre = CentreOf(emitter.Index, h);
    for (int a = 0; a < 3; ++a)
    {
      node.Lower[a] = std::min(node.Lower[a], emitter.Index[a]);
      node.Upper[a] = std::max(node.Upper[a], emitter.Index[a]);
      node.Centre[a] += total * centre[a];
    }
    weight += total;
  }
  for (int a = 0; a < 3; ++a)
  {
    node.Centre[a] /= weight;
  }
  const int n = static_cast<int>(this->Nodes.size());
  this->Nodes.push_back(node);
  if (end - begin > 1)
  {
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      if ((node.Upper[a] - node.Lower[a]) * h[a] > (node.Upper[axis] - node.Lower[axis]) * h[axis])
      {
        axis = a;
      }
    }
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(this->Emitters.begin() + begin, this->Emitters.begin() + middle,
      this->Emitters.begin() + end, [axis](const Emitter& x, const Emitter& y)
      { return x.Index[axis] < y.Index[axis] || (x.Index[axis] == y.Index[axis] && x.Voxel < y.Voxel); });
    const int lower = this->BuildNode(begin, middle);
    const int upper = this->BuildNode(middle, end);
    this->Nodes[n].Children = { lower, upper };
  }
  return n;
}

void DirectLight::EscapeOfEmitters()
{
  const Medium& medium = this->Emitting;
  const int channels = medium.GetNumberOfChannels();
  const std::array<int, 3>& extent = medium.GetExtent();
  const std::array<double, 3>& h = medium.GetSpacing();
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->Emitters.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType e = begin; e < end; ++e)
      {
        Emitter& emitter = this->Emitters[e];
        const Point centre = CentreOf(emitter.Index, h);
        emitter.Escape = {};
        for (const CubePixel& pixel : this->Tables.GetPixels())
        {
          // Where the pixel's ray leaves the grid, just inside it.
          double exit = std::numeric_limits<double>::infinity();
          for (int a = 0; a < 3; ++a)
          {
            const double d = pixel.Direction[a];
            if (d != 0.0)
            {
              exit = std::min(exit, ((d > 0.0 ? extent[a] * h[a] : 0.0) - centre[a]) / d);
            }
          }
          exit *= 1.0 - 1e-9;
          const Point boundary = { centre[0] + exit * pixel.Direction[0],
            centre[1] + exit * pixel.Direction[1], centre[2] + exit * pixel.Direction[2] };
          const Transmission path = Transmit(medium, centre, boundary, false);
          if (path.Blocked)
          {
            continue;
          }
          for (int c = 0; c < channels; ++c)
          {
            const double sigma = medium.Extinction[emitter.Voxel * channels + c];
            emitter.Escape[c] += emitter.Radiance[c] * pixel.SolidAngle *
              CellModel::CollisionCrossSection(sigma, pixel) * std::exp(-path.Depth[c]);
          }
        }
      }
    });
}

void DirectLight::Conserve(const std::vector<double>& collected)
{
  // Per unit power, what the clusters above an emitter delivered on its behalf.
  const int channels = this->Emitting.GetNumberOfChannels();
  this->NodeScale.assign(this->Nodes.size(), { 1.0, 1.0, 1.0 });
  this->SmallestCorrection = 1.0;
  this->LargestCorrection = 1.0;
  bool first = true;
  const std::function<void(int, std::array<double, 3>)> descend =
    [&](int n, std::array<double, 3> perPower)
  {
    Cluster& node = this->Nodes[n];
    for (int c = 0; c < channels; ++c)
    {
      perPower[c] += node.Power[c] > 0.0 ? collected[n * 3 + c] / node.Power[c] : 0.0;
    }
    if (node.Children[0] >= 0)
    {
      descend(node.Children[0], perPower);
      descend(node.Children[1], perPower);
      for (int c = 0; c < channels; ++c)
      {
        double weighted = 0.0;
        for (int child : node.Children)
        {
          weighted += this->Nodes[child].Power[c] * this->NodeScale[child][c];
        }
        this->NodeScale[n][c] = node.Power[c] > 0.0 ? weighted / node.Power[c] : 1.0;
      }
      return;
    }
    const Emitter& emitter = this->Emitters[node.Begin];
    for (int c = 0; c < channels; ++c)
    {
      const double delivered = perPower[c] * emitter.Power[c] + emitter.Escape[c];
      const double scale = delivered > 0.0 ? emitter.Power[c] / delivered : 1.0;
      this->NodeScale[n][c] = scale;
      if (emitter.Power[c] > 0.0)
      {
        this->SmallestCorrection = first ? scale : std::min(this->SmallestCorrection, scale);
        this->LargestCorrection = first ? scale : std::max(this->LargestCorrection, scale);
        first = false;
      }
    }
  };
  if (!this->Nodes.empty())
  {
    descend(0, { 0.0, 0.0, 0.0 });
  }
}

bool DirectLight::Compute(const Progress& progress)
{
  const Clock::time_point start = Clock::now();
  const Medium& medium = this->Emitting;
  const int channels = medium.GetNumberOfChannels();
  const std::size_t voxels = medium.GetNumberOfVoxels();
  const std::size_t values = voxels * channels;
  this->SourceFaces.assign(values * FaceCount, 0.0f);
  this->EmitterFaces.assign(values * FaceCount, 0.0f);
  this->Radiosity.assign(values, 0.0f);
  this->IncidentRadiation.assign(values, 0.0f);
  this->AbsorbedPower.assign(values, 0.0);
  this->EmittedPower.assign(values, 0.0);
  this->EscapedPower.assign(values, 0.0);

  // The emitters: voxels that send light in some channel.
  this->Emitters.clear();
  this->Nodes.clear();
  const std::array<int, 3>& extent = medium.GetExtent();
  CellUpdate own;
  std::array<double, 3> totalPower{};
  for (std::size_t v = 0; v < voxels; ++v)
  {
    Emitter emitter{};
    bool emits = false;
    for (int c = 0; c < channels; ++c)
    {
      const std::size_t n = v * channels + c;
      if (medium.Emission[n] > 0.0f && medium.Extinction[n] > 0.0f)
      {
        this->Cell.Update(
          { medium.Extinction[n], medium.Albedo[n], medium.Emission[n], medium.Anisotropy[n] },
          CellModel::Gather(), own);
        emitter.Radiance[c] = own.Faces[0];
        emitter.Power[c] = own.LeavingPower;
        totalPower[c] += own.LeavingPower;
        emits = emits || own.LeavingPower > 0.0;
      }
    }
    if (emits)
    {
      emitter.Voxel = v;
      emitter.Index = { static_cast<int>(v % extent[0]), static_cast<int>((v / extent[0]) % extent[1]),
        static_cast<int>(v / (static_cast<std::size_t>(extent[0]) * extent[1])) };
      this->Emitters.push_back(emitter);
    }
  }
  if (!this->Emitters.empty())
  {
    this->BuildNode(0, this->Emitters.size());
  }
  this->EscapeOfEmitters();

  // Batches of receivers between progress reports: the first pass counts what every cluster
  // delivers, the second applies the conservative factors and updates the cells.
  const vtkIdType batch = std::max<vtkIdType>(1, static_cast<vtkIdType>(voxels / 32));
  const auto run = [&](ReceiverPass& pass, double from, double share)
  {
    for (vtkIdType begin = 0; begin < static_cast<vtkIdType>(voxels); begin += batch)
    {
      const vtkIdType end = std::min<vtkIdType>(begin + batch, static_cast<vtkIdType>(voxels));
      if (!this->Nodes.empty())
      {
        vtkSMPTools::For(begin, end, pass);
      }
      if (progress && !progress(from + share * static_cast<double>(end) / voxels))
      {
        return false;
      }
    }
    return true;
  };
  const double largest = std::max({ totalPower[0], totalPower[1], totalPower[2] });
  FixedPointSums collectedSums(this->Nodes.size() * 3, largest);
  ReceiverPass counting(*this, &collectedSums);
  if (!run(counting, 0.0, 0.5))
  {
    return false;
  }
  std::vector<double> collected(this->Nodes.size() * 3);
  for (std::size_t n = 0; n < collected.size(); ++n)
  {
    collected[n] = collectedSums.Get(n);
  }
  this->Conserve(collected);
  ReceiverPass shading(*this, nullptr);
  if (!this->Nodes.empty())
  {
    if (!run(shading, 0.5, 0.5))
    {
      return false;
    }
  }
  else
  {
    // Nothing emits: the outputs stay 0.
    if (progress && !progress(1.0))
    {
      return false;
    }
  }
  for (std::size_t n = 0; n < this->Nodes.size(); ++n)
  {
    const Cluster& node = this->Nodes[n];
    if (node.Children[0] < 0)
    {
      const Emitter& emitter = this->Emitters[node.Begin];
      for (int c = 0; c < channels; ++c)
      {
        this->EscapedPower[emitter.Voxel * channels + c] = emitter.Escape[c] * this->NodeScale[n][c];
      }
    }
  }
  this->RaysPerReceiver = voxels > 0 ? shading.CountRays() / voxels : 0.0;
  this->Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return true;
}

void DirectLight::AddTo(SweepOutputs& outputs, const std::vector<double>& escapedSource) const
{
  const double volume = this->Emitting.GetVoxelVolume();
  for (std::size_t n = 0; n < this->Radiosity.size(); ++n)
  {
    outputs.Radiosity[n] += this->Radiosity[n];
    outputs.IncidentRadiation[n] += this->IncidentRadiation[n];
    outputs.AbsorbedPowerDensity[n] += static_cast<float>(this->AbsorbedPower[n] / volume);
    outputs.Absorbed[n] += this->AbsorbedPower[n];
    outputs.Emitted[n] += this->EmittedPower[n];
    outputs.Escaped[n] += this->EscapedPower[n] + escapedSource[n];
  }
}

} // namespace globalcube
