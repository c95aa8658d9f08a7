// SPDX-License-Identifier: BSD-3-Clause
#include "DirectLight.h"

#include "CellModel.h"
#include "CubeTables.h"
#include "Distribution.h"
#include "FaceSlots.h"
#include "FirstScattering.h"
#include "FixedPointSums.h"
#include "Medium.h"
#include "SweepOperator.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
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

/// The largest optical size (the largest extinction of its translucent emitters times its
/// diagonal) of a cluster that stands for its emitters.
constexpr double ThinCluster = 0.05;

/// The relative spread of the near field's light over a pixel's centre and corner rays below
/// which its centre ray stands for it.
constexpr double NearFieldVariation = 0.05;

/// Optical depths beyond which the direct light is dropped (exp(-50) of the source).
constexpr double NegligibleDepth = 50.0;

/// The parts of a node's light, each made conservative on its own (DirectLight::Conserve): part
/// f < FaceCount is the light of its opaque emitters' uncovered faces facing direction f, part
/// VolumePart the volume light of its translucent emitters. A leaf's parts share one factor, so
/// the near field, which gathers single emitters, deposits all of a leaf's light as VolumePart.
constexpr int VolumePart = FaceCount;
constexpr int LightParts = FaceCount + 1;

/// Where part @p part of node @p n is in DirectLight::NodeScale; its channel c of the collected
/// power is at 3 times this plus c.
std::size_t PartIndex(int n, int part)
{
  return static_cast<std::size_t>(n) * LightParts + part;
}

/// The length unit of the geometry: the longest voxel edge. Points and distances are measured in
/// it, on the voxel's shape, so that a grid scaled as a whole gives the same rays bit for bit.
double UnitOf(const Medium& medium)
{
  const std::array<double, 3>& h = medium.GetSpacing();
  return std::max({ h[0], h[1], h[2] });
}

/// The voxel's edges in that unit.
std::array<double, 3> ShapeOf(const Medium& medium)
{
  const std::array<double, 3>& h = medium.GetSpacing();
  const double unit = UnitOf(medium);
  return { h[0] / unit, h[1] / unit, h[2] / unit };
}

/// The squared distance from @p point to the box of voxels [@p lower, @p upper], in the unit of
/// UnitOf (0 inside it).
double SquaredGapToBox(const Medium& medium, const std::array<double, 3>& point,
  const std::array<int, 3>& lower, const std::array<int, 3>& upper)
{
  const std::array<double, 3> h = ShapeOf(medium);
  double gap = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double from = lower[a] * h[a];
    const double to = (upper[a] + 1) * h[a];
    const double outside = point[a] < from ? from - point[a] : (point[a] > to ? point[a] - to : 0.0);
    gap += outside * outside;
  }
  return gap;
}

/// The distance (world units) from a voxel's centre to its boundary along the unit @p direction.
double CentreExit(const Medium& medium, const std::array<double, 3>& direction)
{
  const std::array<double, 3> h = ShapeOf(medium);
  const double unit = UnitOf(medium);
  double exit = INFINITY;
  for (int a = 0; a < 3; ++a)
  {
    if (direction[a] != 0.0)
    {
      exit = std::min(exit, 0.5 * h[a] * unit / std::fabs(direction[a]));
    }
  }
  return exit;
}

/// The voxel index along axis @p a of the point at @p x (clamped to the grid).
int CellOf(double x, double spacing, int extent)
{
  return std::clamp(static_cast<int>(std::floor(x / spacing)), 0, extent - 1);
}

/**
 * Visits the voxels the segment from @p from to @p to crosses after the voxel of @p from
 * (Amanatides-Woo), up to the voxel of @p to or the grid's boundary: @p visit(cell, voxel, chord)
 * gets each one's index, linear index and chord (world units) and returns false to stop.
 */
template <typename Visit>
void Traverse(const Medium& medium, const Point& from, const Point& to, Visit&& visit)
{
  const std::array<int, 3>& extent = medium.GetExtent();
  const std::array<double, 3> h = ShapeOf(medium);
  const double unit = UnitOf(medium);
  std::array<int, 3> cell{};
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
  }
  length = std::sqrt(length);
  for (int a = 0; a < 3; ++a)
  {
    step[a] = d[a] > 0.0 ? 1 : (d[a] < 0.0 ? -1 : 0);
    next[a] = step[a] == 0 ? std::numeric_limits<double>::infinity()
                           : ((cell[a] + (step[a] > 0 ? 1 : 0)) * h[a] - from[a]) / d[a];
    delta[a] = step[a] == 0 ? 0.0 : h[a] / std::fabs(d[a]);
  }
  double t = 0.0;
  bool first = true;
  while (true)
  {
    const int a = next[0] <= next[1] ? (next[0] <= next[2] ? 0 : 2) : (next[1] <= next[2] ? 1 : 2);
    const double end = std::min(next[a], 1.0);
    if (!first && !visit(cell, medium.Index(cell[0], cell[1], cell[2]), (end - t) * length * unit))
    {
      return;
    }
    if (next[a] >= 1.0)
    {
      return;
    }
    first = false;
    t = next[a];
    cell[a] += step[a];
    next[a] += delta[a];
    if (cell[a] < 0 || cell[a] >= extent[a])
    {
      return;
    }
  }
}

/// Whether voxel @p cell lies in the box [@p lower, @p upper] of voxel indices.
bool InBox(
  const std::array<int, 3>& cell, const std::array<int, 3>& lower, const std::array<int, 3>& upper)
{
  return cell[0] >= lower[0] && cell[0] <= upper[0] && cell[1] >= lower[1] && cell[1] <= upper[1] &&
    cell[2] >= lower[2] && cell[2] <= upper[2];
}

/**
 * The optical depth from @p from to @p to through the voxels between them (Traverse), not
 * counting the voxel of @p from (the receiver: its own chord is its cell model's business) and
 * stopping where the segment enters the box [@p lower, @p upper] of voxel indices (the source:
 * what happens inside it is in its intensity); with @p lower null, up to @p to itself.
 */
Transmission Transmit(const Medium& medium, const Point& from, const Point& to,
  const std::array<int, 3>* lower = nullptr, const std::array<int, 3>* upper = nullptr)
{
  const int channels = medium.GetNumberOfChannels();
  Transmission result;
  Traverse(medium, from, to,
    [&](const std::array<int, 3>& cell, std::size_t voxel, double chord)
    {
      if (lower && InBox(cell, *lower, *upper))
      {
        return false;
      }
      if (!(chord > 0.0))
      {
        return true;
      }
      double shallowest = INFINITY;
      for (int c = 0; c < channels; ++c)
      {
        const double sigma = medium.Extinction[voxel * channels + c];
        result.Depth[c] += std::isinf(sigma) ? INFINITY : sigma * chord;
        result.LastExtinction[c] = sigma;
        shallowest = std::min(shallowest, result.Depth[c]);
      }
      result.Blocked = shallowest > NegligibleDepth;
      return !result.Blocked;
    });
  return result;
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

} // namespace

/**
 * The light of the emitters at a range of receivers: with Collected set, the power each emitter
 * (leaf node) and cluster delivers (the first pass); else the pixel radiances and the cell updates
 * with the conservative factors (the second).
 */
class DirectLight::ReceiverPass
{
public:
  ReceiverPass(DirectLight& light, FixedPointSums* collected)
    : Light(light)
    , TheMedium(light.Emitting)
    , Channels(light.Emitting.GetNumberOfChannels())
    , Collected(collected)
    , CentreShift(std::array<double, 3>{})
    , Arrival(std::array<std::array<double, 4>, 3>{})
    , AimedMeanShift(std::array<double, 3>{})
    , AimedSecond(std::array<std::array<double, 3>, 3>{})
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
  /// What one receiver needs per channel, fixed before it meets the emitters.
  struct Receiver
  {
    std::size_t Voxel;
    std::array<int, 3> Index;
    Point Centre;
    ThickChannels<3> Thick;
    std::array<double, 3> Extinction;
    std::array<double, 3> UniformEscape;
    /// Per channel, whether its first scattering leaves as a lobe (FirstScattering.h), which
    /// needs the direction the direct light arrives along.
    std::array<bool, 3> Anisotropic;
  };

  void Receive(std::size_t p)
  {
    Receiver receiver;
    receiver.Voxel = p;
    receiver.Index = this->TheMedium.Coordinates(p);
    receiver.Centre = CentreOf(receiver.Index, ShapeOf(this->TheMedium));
    receiver.Thick = this->ThickOf(p);
    for (int c = 0; c < this->Channels; ++c)
    {
      receiver.Extinction[c] = this->TheMedium.Extinction[p * this->Channels + c];
      receiver.UniformEscape[c] = this->Light.Cell.UniformEscapeProbability(receiver.Extinction[c]);
      receiver.Anisotropic[c] = this->Light.Settings.ExactFirstScattering &&
        FirstScattering::HasLobe(this->TheMedium, p * this->Channels + c);
    }
    std::vector<int>& touched = this->Touched.Local();
    touched.clear();
    double total = 0.0; // the light so far at the receiver, summed over the channels
    if (this->Light.NearEmitter[p])
    {
      total += this->GatherNearField(receiver, touched);
    }
    // The cut: a cluster stands for its emitters where it looks small (the opening angle) or
    // where a bound on its light is below ClusterError times the receiver's light (Lightcuts);
    // else the cluster with the largest bound is refined. The receiver's light for the criterion
    // is the near field's and the clusters' unshadowed; rays go only to the clusters of the cut.
    std::vector<CutEntry>& cut = this->Cut.Local();
    cut.clear();
    const auto byBound = [](const CutEntry& x, const CutEntry& y) { return x.Bound < y.Bound; };
    const auto expand = [&](int n)
    {
      const Cluster& node = this->Light.Nodes[n];
      CutEntry entry{ 0.0, n, 0.0 };
      if (!this->Outside(receiver, node))
      {
        entry.Bound = node.Children[0] < 0 ? 0.0 : INFINITY; // a leaf: in the near field
        entry.Node = node.Children[0] < 0 ? -1 : n;
      }
      else
      {
        entry.Estimate = this->Unshadowed(receiver, node);
        entry.Bound = this->Small(receiver, node) ? 0.0 : this->Bound(receiver, node);
      }
      total += entry.Estimate;
      cut.push_back(entry);
      std::push_heap(cut.begin(), cut.end(), byBound);
    };
    expand(0);
    while (!cut.empty() && cut.front().Bound > this->Light.Settings.ClusterError * total)
    {
      std::pop_heap(cut.begin(), cut.end(), byBound);
      const CutEntry refined = cut.back();
      cut.pop_back();
      total -= refined.Estimate;
      const Cluster& node = this->Light.Nodes[refined.Node];
      if (node.Children[0] >= 0)
      {
        expand(node.Children[0]);
        expand(node.Children[1]);
      }
    }
    for (const CutEntry& entry : cut)
    {
      if (entry.Node >= 0)
      {
        if (this->Light.Nodes[entry.Node].Children[0] < 0)
        {
          this->AddEmitter(receiver, entry.Node, touched);
        }
        else
        {
          this->AddCluster(receiver, entry.Node, touched);
        }
      }
    }
    if (!this->Collected)
    {
      this->Update(receiver, touched);
    }
  }

  /// Whether all of @p node's emitters lie beyond the receiver's near field (none is gathered by
  /// its pixels' rays): only then does it stand for them.
  bool Outside(const Receiver& receiver, const Cluster& node) const
  {
    const int nearField = this->Light.Settings.NearField;
    for (int a = 0; a < 3; ++a)
    {
      if (node.Upper[a] < receiver.Index[a] - nearField ||
        node.Lower[a] > receiver.Index[a] + nearField)
      {
        return true;
      }
    }
    return false;
  }

  /// Whether @p node looks small from the receiver: its size over its distance is below the
  /// opening angle (Barnes-Hut), and it is optically thin, so that its representative rays stand
  /// for it.
  bool Small(const Receiver& receiver, const Cluster& node) const
  {
    const std::array<double, 3> h = ShapeOf(this->TheMedium);
    const double gap = SquaredGapToBox(this->TheMedium, receiver.Centre, node.Lower, node.Upper);
    double size = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double edge = (node.Upper[a] + 1 - node.Lower[a]) * h[a];
      size += edge * edge;
    }
    const double angle = this->Light.Settings.OpeningAngle;
    // Its path ends where it enters the cluster's box: the light of translucent emitters inside
    // is attenuated on the way out by up to its optical size, which must stay small.
    const double unit = UnitOf(this->TheMedium);
    const double opticalSize = node.Extinction * std::sqrt(size) * unit;
    return size < angle * angle * gap && opticalSize <= ThinCluster;
  }

  /// The light of @p node at the receiver without shadows, summed over the channels: its whole
  /// intensity from its centre over the squared distance.
  double Unshadowed(const Receiver& receiver, const Cluster& node) const
  {
    const std::array<double, 3> h = ShapeOf(this->TheMedium);
    const double unit = UnitOf(this->TheMedium);
    double distance2 = 0.0;
    double intensity = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double d = 0.5 * (node.Lower[a] + node.Upper[a] + 1) * h[a] - receiver.Centre[a];
      distance2 += d * d;
    }
    for (int c = 0; c < this->Channels; ++c)
    {
      intensity += node.Isotropic[c];
      for (int f = 0; f < FaceCount; ++f)
      {
        intensity += node.FaceIntensity[f][c] / M_PI;
      }
    }
    return intensity / (distance2 * unit * unit);
  }

  /// A bound on the light of @p node at the receiver, summed over the channels: its largest
  /// intensity (twice the isotropic part bounds a translucent emitter's collision cross-section
  /// over its mean) over the squared distance to its box; 0 for a single emitter (nothing to
  /// refine).
  double Bound(const Receiver& receiver, const Cluster& node) const
  {
    if (node.Children[0] < 0)
    {
      return 0.0;
    }
    const double unit = UnitOf(this->TheMedium);
    const double gap = SquaredGapToBox(this->TheMedium, receiver.Centre, node.Lower, node.Upper);
    double intensity = 0.0;
    for (int c = 0; c < this->Channels; ++c)
    {
      intensity += 2.0 * node.Isotropic[c];
      for (int f = 0; f < FaceCount; ++f)
      {
        intensity += node.FaceIntensity[f][c];
      }
    }
    return gap > 0.0 ? intensity / (gap * unit * unit) : INFINITY;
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

  /**
   * A cluster: its translucent emitters isotropically from their power-weighted centre, and each
   * direction of its opaque emitters' uncovered faces that the receiver lies in front of, by its
   * cosine from those faces' weighted centre, just outside them; each path ends where it enters
   * the cluster's box.
   */
  void AddCluster(const Receiver& receiver, int n, std::vector<int>& touched)
  {
    const Cluster& node = this->Light.Nodes[n];
    const std::array<double, 3> h = ShapeOf(this->TheMedium);
    const auto send = [&](const Point& at, int face)
    {
      Point direction{};
      double distance2 = 0.0;
      if (!this->Aim(receiver, at, direction, distance2))
      {
        return;
      }
      const Transmission path =
        Transmit(this->TheMedium, receiver.Centre, at, &node.Lower, &node.Upper);
      if (path.Blocked)
      {
        return;
      }
      std::array<double, 3> intensity{};
      for (int c = 0; c < this->Channels; ++c)
      {
        intensity[c] = face < 0 ? node.Isotropic[c]
                                : node.FaceIntensity[face][c] * std::fabs(direction[face / 2]);
      }
      this->Arrive(receiver, n, face < 0 ? VolumePart : face,
        { at, &node.Lower, &node.Upper, path }, direction, distance2, intensity, path, touched);
    };
    double isotropic = 0.0;
    for (int c = 0; c < this->Channels; ++c)
    {
      isotropic += node.Isotropic[c];
    }
    if (isotropic > 0.0)
    {
      send(node.Centre, -1);
    }
    for (int f = 0; f < FaceCount; ++f)
    {
      double intensity = 0.0;
      for (int c = 0; c < this->Channels; ++c)
      {
        intensity += node.FaceIntensity[f][c];
      }
      const int axis = f / 2;
      const double outwards = f % 2 ? 1.0 : -1.0;
      Point at = node.FaceCentre[f];
      at[axis] += outwards * 1e-6 * h[axis];
      if (intensity > 0.0 && outwards * (receiver.Centre[axis] - at[axis]) > 0.0)
      {
        send(at, f);
      }
    }
  }

  /**
   * A single emitter from afar. A translucent one sends, from its centre, its radiance times its
   * collision cross-section towards the receiver; its light leaves from points a mean distance
   * <l> = <s^2> / (2 <s>) from its exit along the direction, not from the centre, so the path
   * outside it is longer than the segment from the centre's exit by the difference, in the voxel
   * next to it. An opaque one sends the light of each uncovered face from the face's centre.
   */
  void AddEmitter(const Receiver& receiver, int n, std::vector<int>& touched)
  {
    const Emitter& emitter = this->Light.Emitters[this->Light.Nodes[n].Begin];
    const std::array<double, 3> h = ShapeOf(this->TheMedium);
    const Point centre = CentreOf(emitter.Index, h);
    bool translucent = false;
    bool opaque = false;
    for (int c = 0; c < this->Channels; ++c)
    {
      const bool infinite =
        std::isinf(this->TheMedium.Extinction[emitter.Voxel * this->Channels + c]);
      opaque = opaque || infinite;
      translucent = translucent || !infinite;
    }
    if (opaque)
    {
      for (int f = 0; f < FaceCount; ++f)
      {
        const int axis = f / 2;
        const double outwards = f % 2 ? 1.0 : -1.0;
        Point at = centre;
        // Just outside the face: the path ends in the voxel the face shines into.
        at[axis] += outwards * 0.5 * h[axis] * (1.0 + 1e-6);
        std::array<double, 3> intensity{};
        double brightest = 0.0;
        for (int c = 0; c < this->Channels; ++c)
        {
          intensity[c] = emitter.FaceIntensity[f][c];
          brightest = std::max(brightest, intensity[c]);
        }
        // Only a face the receiver lies in front of.
        if (!(brightest > 0.0) || outwards * (receiver.Centre[axis] - at[axis]) <= 0.0)
        {
          continue;
        }
        Point direction{};
        double distance2 = 0.0;
        if (!this->Aim(receiver, at, direction, distance2))
        {
          continue;
        }
        const Transmission path =
          Transmit(this->TheMedium, receiver.Centre, at, &emitter.Index, &emitter.Index);
        if (path.Blocked)
        {
          continue;
        }
        for (double& value : intensity)
        {
          value *= std::fabs(direction[axis]);
        }
        this->Arrive(receiver, n, f, { at, &emitter.Index, &emitter.Index, path }, direction,
          distance2, intensity, path, touched);
      }
    }
    if (!translucent)
    {
      return;
    }
    Point direction{};
    double distance2 = 0.0;
    if (!this->Aim(receiver, centre, direction, distance2))
    {
      return;
    }
    const Transmission straight =
      Transmit(this->TheMedium, receiver.Centre, centre, &emitter.Index, &emitter.Index);
    if (straight.Blocked)
    {
      return;
    }
    Transmission path = straight;
    const CubeTables& tables = this->Light.Tables;
    const CubePixel& emitting =
      tables.GetPixel(PixelAlong(tables, { -direction[0], -direction[1], -direction[2] }));
    const double centreExit = CentreExit(this->TheMedium, direction);
    double secondMoment = 0.0;
    for (int j = 0; j < 3; ++j)
    {
      secondMoment += emitting.ChordWeight[j] * emitting.ChordNode[j] * emitting.ChordNode[j];
    }
    const double meanExit = secondMoment / (2.0 * emitting.MeanChord);
    std::array<double, 3> intensity{};
    for (int c = 0; c < this->Channels; ++c)
    {
      const double sigma = this->TheMedium.Extinction[emitter.Voxel * this->Channels + c];
      if (std::isinf(sigma))
      {
        continue; // its faces' light is sent above
      }
      path.Depth[c] += path.LastExtinction[c] * std::max(0.0, centreExit - meanExit);
      intensity[c] = emitter.Radiance[c] * CellModel::CollisionCrossSection(sigma, emitting);
    }
    this->Arrive(receiver, n, VolumePart, { centre, &emitter.Index, &emitter.Index, straight },
      direction, distance2, intensity, path, touched);
  }

  /// The unit vector and squared distance from the receiver's centre to @p at; counts the ray.
  bool Aim(const Receiver& receiver, const Point& at, Point& direction, double& distance2)
  {
    distance2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      direction[a] = at[a] - receiver.Centre[a];
      distance2 += direction[a] * direction[a];
    }
    if (!(distance2 > 0.0))
    {
      return false;
    }
    const double distance = std::sqrt(distance2);
    for (double& x : direction)
    {
      x /= distance;
    }
    ++this->Rays.Local();
    return true;
  }

  /// Where aimed light comes from: the point it is sent from, the voxel box it ends at
  /// (Transmit's @p lower, @p upper), and Transmit's path to it from the receiver's centre (before
  /// any depth the source adds of its own).
  struct Target
  {
    const Point& At;
    const std::array<int, 3>* Lower;
    const std::array<int, 3>* Upper;
    const Transmission& Path;
  };

  /// The light of part @p part of node @p n arriving along @p direction: into the pixel that
  /// looks at it, and into the faces that pixel's light enters (its own ray, vacuum, or past the
  /// neighbour's half chord).
  void Arrive(const Receiver& receiver, int n, int part, const Target& from, const Point& direction,
    double distance2, const std::array<double, 3>& intensity, const Transmission& path,
    std::vector<int>& touched)
  {
    const std::array<double, 3>& scale = this->Light.Scale(n, part);
    const CubeTables& tables = this->Light.Tables;
    const int k = PixelAlong(tables, direction);
    const CubePixel& pixel = tables.GetPixel(k);
    const double unit = UnitOf(this->TheMedium);
    const double unit2 = unit * unit;
    const double centreExit = CentreExit(this->TheMedium, direction);
    for (int c = 0; c < this->Channels; ++c)
    {
      // Irradiance-like: the intensity towards the receiver over the squared distance.
      const double arriving = intensity[c] * std::exp(-path.Depth[c]) / (distance2 * unit2);
      if (!(arriving > 0.0))
      {
        continue;
      }
      const double radiance = arriving / pixel.SolidAngle;
      std::array<double, 3> slot{};
      for (int a = 0; a < 3; ++a)
      {
        slot[a] = radiance * this->SlotTransmittance(receiver, from, k, a, c);
      }
      this->Deposit(receiver, k, c, radiance, slot, n, part, direction, touched);
      if (!this->Collected)
      {
        // G at the centre: the cell model passes the pixel's light through the receiver's half
        // chord along the pixel; this light comes along the exact direction.
        const double sigma = receiver.Extinction[c];
        const double exact = std::isinf(sigma) ? 0.0 : std::exp(-sigma * centreExit);
        const double alongPixel =
          std::isinf(sigma) ? 0.0 : std::exp(-sigma * tables.GetReceiverExit(k));
        this->CentreShift.Local()[c] += scale[c] * arriving * (exact - alongPixel);
      }
    }
    if (!this->Collected)
    {
      this->AddAimedMean(receiver, scale, from, intensity, path);
    }
  }

  /**
   * What the voxel mean of G (VoxelMeans.h) needs of the aimed light, which is known exactly: its
   * mean over the receiver, over 2^3 Gauss-Legendre points each with its own path to the source
   * and its own depth inside the receiver, less its value at the centre; and its second
   * differences along the axes, from its values at the six neighbours' centres, which the centred
   * differences of G take in and this exact mean replaces. The light of a partly shadowed source,
   * or behind a change of extinction, is not smooth across the receiver.
   */
  void AddAimedMean(const Receiver& receiver, const std::array<double, 3>& scale,
    const Target& from, const std::array<double, 3>& intensity, const Transmission& path)
  {
    const Medium& medium = this->TheMedium;
    const std::array<int, 3>& extent = medium.GetExtent();
    const std::array<double, 3> h = ShapeOf(medium);
    const double unit = UnitOf(medium);
    const Transmission& centre = from.Path;
    // The aimed light at x in voxel @p index: the receiver's path to the source, changed by the
    // part from x, plus the depth inside x's voxel; NaN in the channels where that voxel is
    // opaque.
    const auto valueAt = [&](const Point& x, const std::array<int, 3>& index,
                           std::array<double, 3>& value)
    {
      const std::size_t voxel = medium.Index(index[0], index[1], index[2]);
      Point d{};
      double r2 = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        d[a] = from.At[a] - x[a];
        r2 += d[a] * d[a];
      }
      const double r = std::sqrt(r2);
      double inside = INFINITY;
      for (int a = 0; a < 3; ++a)
      {
        if (d[a] != 0.0)
        {
          const double wall = (index[a] + (d[a] > 0.0 ? 1 : 0)) * h[a];
          inside = std::min(inside, (wall - x[a]) / (d[a] / r));
        }
      }
      const bool atCentre = index == receiver.Index && x == receiver.Centre;
      const Transmission own =
        atCentre ? centre : Transmit(medium, x, from.At, from.Lower, from.Upper);
      value = {};
      for (int c = 0; c < this->Channels; ++c)
      {
        const double sigma = medium.Extinction[voxel * this->Channels + c];
        if (std::isinf(sigma))
        {
          value[c] = NAN;
        }
        else if (!own.Blocked)
        {
          const double depth =
            path.Depth[c] + own.Depth[c] - centre.Depth[c] + sigma * inside * unit;
          value[c] = intensity[c] * std::exp(-depth) / (r2 * unit * unit);
        }
      }
    };
    std::array<double, 3> atCentre{};
    valueAt(receiver.Centre, receiver.Index, atCentre);
    const double node = 0.5 / std::sqrt(3.0);
    std::array<double, 3> mean{};
    for (int point = 0; point < 8; ++point)
    {
      Point x{};
      for (int a = 0; a < 3; ++a)
      {
        x[a] = receiver.Centre[a] + ((point >> a) & 1 ? node : -node) * h[a];
      }
      std::array<double, 3> value{};
      valueAt(x, receiver.Index, value);
      for (int c = 0; c < this->Channels; ++c)
      {
        mean[c] += value[c] / 8.0;
      }
    }
    std::array<std::array<double, 3>, 3>& second = this->AimedSecond.Local();
    for (int a = 0; a < 3; ++a)
    {
      if (receiver.Index[a] == 0 || receiver.Index[a] == extent[a] - 1)
      {
        continue;
      }
      std::array<std::array<double, 3>, 2> side{};
      for (int s = 0; s < 2; ++s)
      {
        std::array<int, 3> index = receiver.Index;
        index[a] += s == 0 ? -1 : 1;
        Point x = receiver.Centre;
        x[a] += (s == 0 ? -1.0 : 1.0) * h[a];
        valueAt(x, index, side[s]);
      }
      for (int c = 0; c < this->Channels; ++c)
      {
        // (NaN: VoxelMeans takes no second difference across a surface, nor in an opaque voxel.)
        const double difference = side[0][c] - 2.0 * atCentre[c] + side[1][c];
        if (!std::isnan(difference))
        {
          second[c][a] += scale[c] * difference;
        }
      }
    }
    for (int c = 0; c < this->Channels; ++c)
    {
      if (!std::isnan(atCentre[c])) // an opaque receiver's G is its surface's
      {
        this->AimedMeanShift.Local()[c] += scale[c] * (mean[c] - atCentre[c]);
      }
    }
  }

  /**
   * Whether the face across axis @p a that the ray of @p pixel leaves a receiver by, in a thick
   * channel @p c, lies against an opaque voxel outside the source's box [@p lower, @p upper] or
   * against the grid's boundary: no light from that source along the pixel enters it. The
   * pixel's own ray is blocked there; a ray aimed at the source that leaves the receiver exactly
   * through an edge or a corner passes that voxel with no chord (Traverse), and its light belongs
   * to the other faces of the edge, not to this one.
   */
  bool ExitIsCovered(const Receiver& receiver, const CubePixel& pixel, int a, int c,
    const std::array<int, 3>& lower, const std::array<int, 3>& upper) const
  {
    if (!receiver.Thick.Channel[c] || !(pixel.ExitMask & (1u << a)))
    {
      return false;
    }
    const std::array<int, 3> m = NeighbourAlong(pixel, a, receiver.Index);
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    if (m[a] < 0 || m[a] >= extent[a])
    {
      return true;
    }
    return !InBox(m, lower, upper) &&
      std::isinf(
        this->TheMedium.Extinction[this->TheMedium.Index(m[0], m[1], m[2]) * this->Channels + c]);
  }

  /// What of the light along pixel @p k from @p from reaches face slot @p a of the receiver,
  /// channel @p c (FaceSlots.h): all of it through the face the ray leaves by (none where that
  /// face is covered, ExitIsCovered), none from vacuum, the part that crosses the neighbour's half
  /// chord otherwise.
  double SlotTransmittance(const Receiver& receiver, const Target& from, int k, int a, int c) const
  {
    const CubePixel& pixel = this->Light.Tables.GetPixel(k);
    switch (SlotLightOf(
      pixel, a, receiver.Thick.Channel[c], receiver.Index, this->TheMedium.GetExtent()))
    {
      case SlotLight::CentreRay:
        return this->ExitIsCovered(receiver, pixel, a, c, *from.Lower, *from.Upper) ? 0.0 : 1.0;
      case SlotLight::Vacuum:
        return 0.0;
      case SlotLight::Neighbour:
        break;
    }
    const std::array<int, 3> m = NeighbourAlong(pixel, a, receiver.Index);
    const double sigma =
      this->TheMedium.Extinction[this->TheMedium.Index(m[0], m[1], m[2]) * this->Channels + c];
    return std::isinf(sigma) ? 0.0 : std::exp(-sigma * this->Light.Tables.GetReceiverExit(k));
  }

  /**
   * Light of part @p part of node @p n along pixel @p k, channel @p c, arriving from @p towards (a
   * unit vector from the receiver): @p radiance on the centre ray, @p slot on the receiving face
   * slots. The first pass counts the power it collides in the receiver (the cell model's sum,
   * CellModel::Update); the second adds it to the pixel, scaled conservative, and where the
   * receiver scatters anisotropically its collided power's direction to the receiver's mean
   * direction of arrival (FirstScattering.h).
   */
  void Deposit(const Receiver& receiver, int k, int c, double radiance,
    const std::array<double, 3>& slot, int n, int part, const Point& towards,
    std::vector<int>& touched)
  {
    const CubePixel& pixel = this->Light.Tables.GetPixel(k);
    const auto collided = [&]()
    {
      const double escape = receiver.UniformEscape[c];
      double entering = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        entering += pixel.FaceShare[a] * (escape * radiance + (1.0 - escape) * slot[a]);
      }
      return pixel.SolidAngle * CellModel::CollisionCrossSection(receiver.Extinction[c], pixel) *
        entering;
    };
    if (this->Collected)
    {
      this->Collected->Add(PartIndex(n, part) * 3 + c, collided());
      return;
    }
    const double scale = this->Light.Scale(n, part)[c];
    if (receiver.Anisotropic[c])
    {
      const double power = scale * collided();
      std::array<double, 4>& arrival = this->Arrival.Local()[c];
      for (int a = 0; a < 3; ++a)
      {
        arrival[a] -= power * towards[a]; // the light travels away from where it comes from
      }
      arrival[3] += power;
    }
    std::vector<float>& radiances = this->Radiance.Local();
    std::vector<float>& faceRadiances = this->FaceRadiance.Local();
    const int entry = k * this->Channels + c;
    if (radiances[entry] == 0.0f && faceRadiances[3 * k * this->Channels + c] == 0.0f &&
      faceRadiances[(3 * k + 1) * this->Channels + c] == 0.0f &&
      faceRadiances[(3 * k + 2) * this->Channels + c] == 0.0f)
    {
      touched.push_back(entry);
    }
    radiances[entry] += static_cast<float>(scale * radiance);
    for (int a = 0; a < 3; ++a)
    {
      faceRadiances[(3 * k + a) * this->Channels + c] += static_cast<float>(scale * slot[a]);
    }
  }

  /**
   * Walks one ray from @p from along @p direction through the receiver's near-field box,
   * compositing the emitters it crosses: @p visit(emitter, channel, radiance) gets each one's
   * light as it arrives at @p from, times @p weight.
   */
  template <typename Visit>
  void WalkNearFieldRay(const Receiver& receiver, const Point& from, const Point& direction,
    double weight, Visit&& visit)
  {
    const Medium& medium = this->TheMedium;
    const int nearField = this->Light.Settings.NearField;
    // Beyond the near-field box from any voxel in it.
    const double reach = 2.0 * (nearField + 1);
    const Point to = { from[0] + reach * direction[0], from[1] + reach * direction[1],
      from[2] + reach * direction[2] };
    std::array<double, 3> depth{};
    Traverse(medium, from, to,
      [&](const std::array<int, 3>& at, std::size_t q, double chord)
      {
        for (int a = 0; a < 3; ++a)
        {
          if (std::abs(at[a] - receiver.Index[a]) > nearField)
          {
            return false;
          }
        }
        const int emitter = this->Light.EmitterAt(q);
        bool open = false;
        for (int c = 0; c < this->Channels; ++c)
        {
          const double sigma = medium.Extinction[q * this->Channels + c];
          if (emitter >= 0 && depth[c] < NegligibleDepth)
          {
            const double opacity = std::isinf(sigma) ? 1.0 : -std::expm1(-sigma * chord);
            const double radiance =
              weight * std::exp(-depth[c]) * opacity * this->Light.Emitters[emitter].Radiance[c];
            if (radiance > 0.0)
            {
              visit(emitter, c, radiance);
            }
          }
          depth[c] += std::isinf(sigma) ? INFINITY : sigma * chord;
          open = open || depth[c] < NegligibleDepth;
        }
        return open;
      });
  }

  /**
   * The light of pixel @p k at the centre of voxel @p start from the emitters of the receiver's
   * near field: @p visit(emitter, channel, radiance) gets each one's, so that the visits sum to
   * the pixel's mean radiance. Where the pixel's centre ray and its four corner rays see the same
   * light (within NearFieldVariation, per channel) the centre ray stands for the pixel, as in the
   * global cube;
   * else its sub-rays (DirectLight::NearFieldRays) sample it: an emitter's edge crosses the pixel,
   * and one ray would see it or miss it (the ray effects next to small sources).
   */
  template <typename Visit>
  void WalkNearField(
    const Receiver& receiver, int k, const std::array<int, 3>& start, Visit&& visit)
  {
    const Point from = CentreOf(start, ShapeOf(this->TheMedium));
    if (!this->MaySeeNearEmitter(from, k))
    {
      return;
    }
    std::vector<std::pair<int, double>>& centre = this->CentreLight.Local();
    centre.clear();
    std::array<double, 3> lowest{};
    std::array<double, 3> highest{};
    this->WalkNearFieldRay(receiver, from, this->Light.Tables.GetPixel(k).Direction, 1.0,
      [&](int emitter, int c, double radiance)
      {
        centre.emplace_back(emitter * 3 + c, radiance);
        highest[c] += radiance;
      });
    lowest = highest;
    for (int corner = 0; corner < 4; ++corner)
    {
      std::array<double, 3> total{};
      this->WalkNearFieldRay(receiver, from, this->Light.NearFieldCorners[4 * k + corner], 1.0,
        [&](int, int c, double radiance) { total[c] += radiance; });
      for (int c = 0; c < this->Channels; ++c)
      {
        lowest[c] = std::min(lowest[c], total[c]);
        highest[c] = std::max(highest[c], total[c]);
      }
    }
    // Per channel, so that each channel of a colour medium is its gray problem.
    std::array<bool, 3> smooth{};
    bool allSmooth = true;
    for (int c = 0; c < this->Channels; ++c)
    {
      smooth[c] = highest[c] - lowest[c] <= NearFieldVariation * highest[c];
      allSmooth = allSmooth && smooth[c];
    }
    for (const std::pair<int, double>& light : centre)
    {
      if (smooth[light.first % 3])
      {
        visit(light.first / 3, light.first % 3, light.second);
      }
    }
    if (allSmooth)
    {
      return;
    }
    const int rays = this->Light.NearFieldRaysPerPixel;
    for (int r = k * rays; r < (k + 1) * rays; ++r)
    {
      const NearFieldRay& ray = this->Light.NearFieldRays[r];
      this->WalkNearFieldRay(receiver, from, ray.Direction, ray.Weight,
        [&](int emitter, int c, double radiance)
        {
          if (!smooth[c])
          {
            visit(emitter, c, radiance);
          }
        });
    }
  }

  /**
   * The emitters within NearField of the receiver, gathered as the global cube does: each pixel's
   * ray walks the near-field box; a thick receiver's face slot past a neighbour sees the
   * neighbour's own ray through the box and, where the neighbour emits, its own light through
   * its half chord.
   */
  double GatherNearField(const Receiver& receiver, std::vector<int>& touched)
  {
    double total = 0.0;
    const CubeTables& tables = this->Light.Tables;
    const Medium& medium = this->TheMedium;
    const std::array<int, 3>& extent = medium.GetExtent();
    const int nearField = this->Light.Settings.NearField;
    const std::array<double, 3> h = ShapeOf(medium);
    std::vector<Point>& nearEmitters = this->NearEmitters.Local();
    nearEmitters.clear();
    std::array<int, 3> at{};
    for (at[2] = std::max(0, receiver.Index[2] - nearField);
         at[2] <= std::min(extent[2] - 1, receiver.Index[2] + nearField); ++at[2])
    {
      for (at[1] = std::max(0, receiver.Index[1] - nearField);
           at[1] <= std::min(extent[1] - 1, receiver.Index[1] + nearField); ++at[1])
      {
        for (at[0] = std::max(0, receiver.Index[0] - nearField);
             at[0] <= std::min(extent[0] - 1, receiver.Index[0] + nearField); ++at[0])
        {
          if (this->Light.EmitterAt(medium.Index(at[0], at[1], at[2])) >= 0)
          {
            nearEmitters.push_back(CentreOf(at, h));
          }
        }
      }
    }
    for (int k = 0; k < tables.GetNumberOfPixels(); ++k)
    {
      const CubePixel& pixel = tables.GetPixel(k);
      this->WalkNearField(receiver, k, receiver.Index,
        [&](int emitter, int c, double radiance)
        {
          std::array<double, 3> slot{};
          for (int a = 0; a < 3; ++a)
          {
            const SlotLight light =
              SlotLightOf(pixel, a, receiver.Thick.Channel[c], receiver.Index, extent);
            const std::array<int, 3>& at = this->Light.Emitters[emitter].Index;
            slot[a] =
              light == SlotLight::CentreRay && !this->ExitIsCovered(receiver, pixel, a, c, at, at)
              ? radiance
              : 0.0;
          }
          this->Deposit(receiver, k, c, radiance, slot, this->Light.LeafOf[emitter], VolumePart,
            pixel.Direction, touched);
          total += pixel.SolidAngle * radiance;
        });
      if (!receiver.Thick.Any)
      {
        continue;
      }
      for (int a = 0; a < 3; ++a)
      {
        if (SlotLightOf(pixel, a, true, receiver.Index, extent) != SlotLight::Neighbour)
        {
          continue;
        }
        const std::array<int, 3> m = NeighbourAlong(pixel, a, receiver.Index);
        const std::size_t q = medium.Index(m[0], m[1], m[2]);
        std::array<double, 3> halfChord{};
        for (int c = 0; c < this->Channels; ++c)
        {
          const double sigma = medium.Extinction[q * this->Channels + c];
          halfChord[c] =
            std::isinf(sigma) ? 0.0 : std::exp(-sigma * tables.GetReceiverExit(k));
        }
        const auto slotOnly = [&](int emitter, int c, double radiance)
        {
          if (receiver.Thick.Channel[c] && radiance > 0.0)
          {
            std::array<double, 3> slot{};
            slot[a] = radiance;
            this->Deposit(receiver, k, c, 0.0, slot, this->Light.LeafOf[emitter], VolumePart,
              pixel.Direction, touched);
          }
        };
        this->WalkNearField(receiver, k, m,
          [&](int emitter, int c, double radiance)
          { slotOnly(emitter, c, halfChord[c] * radiance); });
        const int emitter = this->Light.EmitterAt(q);
        for (int c = 0; emitter >= 0 && c < this->Channels; ++c)
        {
          slotOnly(emitter, c, (1.0 - halfChord[c]) * this->Light.Emitters[emitter].Radiance[c]);
        }
      }
    }
    return total;
  }

  /**
   * Whether a ray of pixel @p k from @p from may meet an emitter of the receiver's near field
   * (NearEmitters): whether the pixel's cone and an emitter's bounding sphere overlap in angle. A
   * pixel's rays lie within sqrt(2) / R of its centre ray (its half diagonal on the unit cube's
   * face, which is at least 1 away).
   */
  bool MaySeeNearEmitter(const Point& from, int k)
  {
    const CubeTables& tables = this->Light.Tables;
    const std::array<double, 3>& direction = tables.GetPixel(k).Direction;
    const std::array<double, 3> h = ShapeOf(this->TheMedium);
    const double radius = 0.5 * std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double pixelRadius = 1.01 * std::sqrt(2.0) / tables.GetResolution();
    for (const Point& centre : this->NearEmitters.Local())
    {
      double distance2 = 0.0;
      double along = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double d = centre[a] - from[a];
        distance2 += d * d;
        along += d * direction[a];
      }
      if (!(distance2 > 0.0))
      {
        continue; // the voxel the walk starts in, which it skips
      }
      const double distance = std::sqrt(distance2);
      if (distance <= radius)
      {
        return true;
      }
      const double angle = std::acos(std::clamp(along / distance, -1.0, 1.0));
      if (angle <= std::asin(radius / distance) + pixelRadius)
      {
        return true;
      }
    }
    return false;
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
        this->Light.UnrelaxedFaces[face] = static_cast<float>(own.Faces[f]);
      }
      this->Light.Radiosity[n] = static_cast<float>(direct.MeanRadiance + own.MeanRadiance);
      this->Light.IncidentRadiation[n] = static_cast<float>(std::max(
        0.0, direct.IncidentRadiation + own.IncidentRadiation + this->CentreShift.Local()[c]));
      this->Light.AimedMeanShift[n] = static_cast<float>(this->AimedMeanShift.Local()[c]);
      for (int a = 0; a < 3; ++a)
      {
        this->Light.AimedSecondDifferences[3 * n + a] =
          static_cast<float>(this->AimedSecond.Local()[c][a]);
      }
      this->Light.AbsorbedPower[n] = direct.AbsorbedPower + own.AbsorbedPower;
      this->Light.EmittedPower[n] = own.EmittedPower;
      const std::array<double, 4>& arrival = this->Arrival.Local()[c];
      if (!this->Light.ArrivalDirection.empty())
      {
        for (int a = 0; a < 3; ++a)
        {
          this->Light.ArrivalDirection[3 * n + a] =
            arrival[3] > 0.0 ? static_cast<float>(arrival[a] / arrival[3]) : 0.0f;
        }
      }
    }
    this->Arrival.Local() = {};
    this->CentreShift.Local() = {};
    this->AimedMeanShift.Local() = {};
    this->AimedSecond.Local() = {};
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

  /// A cluster in the cut: a bound on its light, and its unshadowed light (Node -1: a leaf in
  /// the near field, gathered by the pixels' rays).
  struct CutEntry
  {
    double Bound;
    int Node;
    double Estimate;
  };

  DirectLight& Light;
  const Medium& TheMedium;
  const int Channels;
  FixedPointSums* Collected;
  vtkSMPThreadLocal<std::vector<CutEntry>> Cut;
  vtkSMPThreadLocal<std::vector<float>> Radiance;
  vtkSMPThreadLocal<std::vector<float>> FaceRadiance;
  vtkSMPThreadLocal<std::vector<int>> Touched;
  /// The centres of the emitters in the near field of the receiver being gathered.
  vtkSMPThreadLocal<std::vector<Point>> NearEmitters;
  /// What a pixel's centre ray saw of the near field: (emitter * 3 + channel, radiance).
  vtkSMPThreadLocal<std::vector<std::pair<int, double>>> CentreLight;
  /// Per channel, what G at the receiver's centre gains from the exact half chords (Arrive).
  vtkSMPThreadLocal<std::array<double, 3>> CentreShift;
  /// Per channel, the collided power times its direction of travel, and the collided power
  /// (Deposit).
  vtkSMPThreadLocal<std::array<std::array<double, 4>, 3>> Arrival;
  /// Per channel, the aimed light's mean over the receiver less its centre value, and per
  /// channel and axis its second difference (AddAimedMean).
  vtkSMPThreadLocal<std::array<double, 3>> AimedMeanShift;
  vtkSMPThreadLocal<std::array<std::array<double, 3>, 3>> AimedSecond;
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
  const std::size_t lobes = FirstScattering::AnyLobe(medium)
    ? values * 3 * sizeof(float) + FirstScattering::EstimateMemory(medium)
    : 0;
  return values * (2 * FaceCount * sizeof(float) + 6 * sizeof(float) + 3 * sizeof(double)) +
    medium.GetNumberOfVoxels() / 8 + lobes;
}

int DirectLight::EmitterAt(std::size_t voxel) const
{
  const auto found = std::lower_bound(this->EmitterOfVoxel.begin(), this->EmitterOfVoxel.end(),
    std::make_pair(voxel, -1));
  return found != this->EmitterOfVoxel.end() && found->first == voxel ? found->second : -1;
}

int DirectLight::BuildNode(std::size_t begin, std::size_t end)
{
  const std::array<double, 3> h = ShapeOf(this->Emitting);
  Cluster node{};
  node.Begin = begin;
  node.End = end;
  node.Lower = this->Emitters[begin].Index;
  node.Upper = node.Lower;
  node.Children = { -1, -1 };
  const int channels = this->Emitting.GetNumberOfChannels();
  double volumeWeight = 0.0;
  std::array<double, FaceCount> faceWeight{};
  for (std::size_t e = begin; e < end; ++e)
  {
    const Emitter& emitter = this->Emitters[e];
    const Point centre = CentreOf(emitter.Index, h);
    for (int c = 0; c < channels; ++c)
    {
      // What it sends beyond its neighbours: a translucent emitter its power, isotropically from
      // its volume; an opaque one the light of its uncovered faces (that of the covered ones goes
      // into the neighbours, the near field's business).
      node.Power[c] += emitter.Power[c];
      if (std::isinf(this->Emitting.Extinction[emitter.Voxel * channels + c]))
      {
        for (int f = 0; f < FaceCount; ++f)
        {
          const double intensity = emitter.FaceIntensity[f][c];
          node.FaceIntensity[f][c] += intensity;
          Point face = centre;
          face[f / 2] += (f % 2 ? 0.5 : -0.5) * h[f / 2];
          for (int a = 0; a < 3; ++a)
          {
            node.FaceCentre[f][a] += intensity * face[a];
          }
          faceWeight[f] += intensity;
        }
        continue;
      }
      node.Isotropic[c] += emitter.Power[c] / (4.0 * M_PI);
      node.Extinction = std::max<double>(
        node.Extinction, this->Emitting.Extinction[emitter.Voxel * channels + c]);
      for (int a = 0; a < 3; ++a)
      {
        node.Centre[a] += emitter.Power[c] * centre[a];
      }
      volumeWeight += emitter.Power[c];
    }
    for (int a = 0; a < 3; ++a)
    {
      node.Lower[a] = std::min(node.Lower[a], emitter.Index[a]);
      node.Upper[a] = std::max(node.Upper[a], emitter.Index[a]);
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    node.Centre[a] = volumeWeight > 0.0 ? node.Centre[a] / volumeWeight : 0.0;
    for (int f = 0; f < FaceCount; ++f)
    {
      node.FaceCentre[f][a] = faceWeight[f] > 0.0 ? node.FaceCentre[f][a] / faceWeight[f] : 0.0;
    }
  }
  const int n = static_cast<int>(this->Nodes.size());
  this->Nodes.push_back(node);
  if (end - begin == 1)
  {
    this->LeafOf[begin] = n;
    return n;
  }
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
    this->Emitters.begin() + end,
    [axis](const Emitter& x, const Emitter& y)
    {
      return x.Index[axis] < y.Index[axis] ||
        (x.Index[axis] == y.Index[axis] && x.Voxel < y.Voxel);
    });
  const int lower = this->BuildNode(begin, middle);
  const int upper = this->BuildNode(middle, end);
  this->Nodes[n].Children = { lower, upper };
  return n;
}

void DirectLight::FindEmitters()
{
  const Medium& medium = this->Emitting;
  const int channels = medium.GetNumberOfChannels();
  const std::size_t voxels = medium.GetNumberOfVoxels();
  const std::array<int, 3>& extent = medium.GetExtent();
  const std::array<double, 3>& h = medium.GetSpacing();
  const std::array<double, 3> faceArea = { h[1] * h[2], h[0] * h[2], h[0] * h[1] };
  this->Emitters.clear();
  CellUpdate own;
  for (std::size_t v = 0; v < voxels; ++v)
  {
    Emitter emitter{};
    emitter.Voxel = v;
    emitter.Index = medium.Coordinates(v);
    bool emits = false;
    for (int c = 0; c < channels; ++c)
    {
      const std::size_t n = v * channels + c;
      if (!(medium.Emission[n] > 0.0f && medium.Extinction[n] > 0.0f))
      {
        continue;
      }
      this->Cell.Update(
        { medium.Extinction[n], medium.Albedo[n], medium.Emission[n], medium.Anisotropy[n] },
        CellModel::Gather(), own);
      emitter.Radiance[c] = own.Faces[0];
      emitter.Power[c] = own.LeavingPower;
      emits = emits || own.LeavingPower > 0.0;
      if (std::isinf(medium.Extinction[n]))
      {
        for (int f = 0; f < FaceCount; ++f)
        {
          std::array<int, 3> m = emitter.Index;
          m[f / 2] += f % 2 ? 1 : -1;
          const bool inside = m[f / 2] >= 0 && m[f / 2] < extent[f / 2];
          if (inside && !std::isinf(medium.Extinction[medium.Index(m[0], m[1], m[2]) * channels + c]))
          {
            emitter.FaceIntensity[f][c] = own.Faces[f] * faceArea[f / 2];
          }
        }
      }
    }
    if (emits)
    {
      this->Emitters.push_back(emitter);
    }
  }
  this->Nodes.clear();
  this->LeafOf.assign(this->Emitters.size(), -1);
  if (!this->Emitters.empty())
  {
    this->BuildNode(0, this->Emitters.size());
  }
  this->EmitterOfVoxel.clear();
  for (std::size_t e = 0; e < this->Emitters.size(); ++e)
  {
    this->EmitterOfVoxel.emplace_back(this->Emitters[e].Voxel, static_cast<int>(e));
  }
  std::sort(this->EmitterOfVoxel.begin(), this->EmitterOfVoxel.end());
  // The receivers with an emitter within NearField along every axis.
  this->NearEmitter.assign(voxels, false);
  const int reach = this->Settings.NearField;
  for (const Emitter& emitter : this->Emitters)
  {
    for (int k = std::max(0, emitter.Index[2] - reach);
         k <= std::min(extent[2] - 1, emitter.Index[2] + reach); ++k)
    {
      for (int j = std::max(0, emitter.Index[1] - reach);
           j <= std::min(extent[1] - 1, emitter.Index[1] + reach); ++j)
      {
        for (int i = std::max(0, emitter.Index[0] - reach);
             i <= std::min(extent[0] - 1, emitter.Index[0] + reach); ++i)
        {
          this->NearEmitter[medium.Index(i, j, k)] = true;
        }
      }
    }
  }
}

void DirectLight::BuildNearFieldRays()
{
  // Each pixel (u, v) of a cube face is split into S x S sub-pixels, a sub-ray through each centre.
  // A sub-ray's weight is its sub-pixel's exact solid angle over the pixel's, so that the
  // pixel's light is the integral over its solid angle however coarse the cube.
  const int R = this->Tables.GetResolution();
  const int S = std::max(1, (this->Settings.NearFieldResolution + R - 1) / R);
  // The solid angle of the rectangle [0, u] x [0, v] of the plane at distance 1, signed.
  const auto rectangleSolidAngle = [](double u, double v)
  { return std::atan(u * v / std::sqrt(1.0 + u * u + v * v)); };
  this->NearFieldRaysPerPixel = S * S;
  this->NearFieldCorners.assign(
    4 * static_cast<std::size_t>(this->Tables.GetNumberOfPixels()), std::array<double, 3>{});
  this->NearFieldRays.assign(
    static_cast<std::size_t>(this->Tables.GetNumberOfPixels()) * S * S, NearFieldRay{});
  for (int k = 0; k < this->Tables.GetNumberOfPixels(); ++k)
  {
    const int i = k % R;
    const int j = (k / R) % R;
    const int face = k / (R * R);
    const int axis = face / 2;
    const double side = face % 2 ? 1.0 : -1.0;
    // The unit direction through (u, v) of this pixel's face of the unit cube.
    const auto directionAt = [&](double u, double v)
    {
      const double norm = std::sqrt(1.0 + u * u + v * v);
      std::array<double, 3> direction{};
      direction[axis] = side / norm;
      direction[(axis + 1) % 3] = u / norm;
      direction[(axis + 2) % 3] = v / norm;
      return direction;
    };
    NearFieldRay* rays = this->NearFieldRays.data() + static_cast<std::size_t>(k) * S * S;
    for (int corner = 0; corner < 4; ++corner)
    {
      this->NearFieldCorners[4 * k + corner] =
        directionAt(-1.0 + 2.0 * (i + (corner & 1)) / R, -1.0 + 2.0 * (j + (corner >> 1)) / R);
    }
    for (int t = 0; t < S; ++t)
    {
      for (int s = 0; s < S; ++s)
      {
        const double step = 2.0 / (R * S);
        const double u0 = -1.0 + (i * S + s) * step;
        const double v0 = -1.0 + (j * S + t) * step;
        NearFieldRay& ray = rays[t * S + s];
        ray.Direction = directionAt(u0 + 0.5 * step, v0 + 0.5 * step);
        ray.Weight =
          (rectangleSolidAngle(u0 + step, v0 + step) - rectangleSolidAngle(u0, v0 + step) -
            rectangleSolidAngle(u0 + step, v0) + rectangleSolidAngle(u0, v0)) /
          this->Tables.GetPixel(k).SolidAngle;
      }
    }
  }
}

void DirectLight::EscapeOfEmitters()
{
  const Medium& medium = this->Emitting;
  const int channels = medium.GetNumberOfChannels();
  const std::array<int, 3>& extent = medium.GetExtent();
  const std::array<double, 3> h = ShapeOf(medium);
  // The transmittance per channel from @p from along @p pixel to the grid's boundary.
  const auto escaping = [&](const Point& from, const CubePixel& pixel)
  {
    double exit = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      const double d = pixel.Direction[a];
      if (d != 0.0)
      {
        exit = std::min(exit, ((d > 0.0 ? extent[a] * h[a] : 0.0) - from[a]) / d);
      }
    }
    exit *= 1.0 - 1e-9; // just inside the grid
    const Point boundary = { from[0] + exit * pixel.Direction[0],
      from[1] + exit * pixel.Direction[1], from[2] + exit * pixel.Direction[2] };
    return Transmit(medium, from, boundary);
  };
  vtkSMPTools::For(0, static_cast<vtkIdType>(this->Emitters.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType e = begin; e < end; ++e)
      {
        Emitter& emitter = this->Emitters[e];
        const Point centre = CentreOf(emitter.Index, h);
        emitter.Escape = {};
        // Translucent channels: the volume emission along every pixel from the centre.
        for (const CubePixel& pixel : this->Tables.GetPixels())
        {
          const Transmission path = escaping(centre, pixel);
          for (int c = 0; c < channels; ++c)
          {
            const double sigma = medium.Extinction[emitter.Voxel * channels + c];
            if (!path.Blocked && !std::isinf(sigma))
            {
              emitter.Escape[c] += emitter.Radiance[c] * pixel.SolidAngle *
                CellModel::CollisionCrossSection(sigma, pixel) * std::exp(-path.Depth[c]);
            }
          }
        }
        // Opaque channels: each uncovered face over its half of the pixels, from its centre.
        for (int f = 0; f < FaceCount; ++f)
        {
          const int axis = f / 2;
          const double outwards = f % 2 ? 1.0 : -1.0;
          bool shines = false;
          for (int c = 0; c < channels; ++c)
          {
            shines = shines || emitter.FaceIntensity[f][c] > 0.0;
          }
          if (!shines)
          {
            continue;
          }
          Point at = centre;
          at[axis] += outwards * 0.5 * h[axis] * (1.0 + 1e-6);
          for (const CubePixel& pixel : this->Tables.GetPixels())
          {
            const double cosine = outwards * pixel.Direction[axis];
            if (cosine <= 0.0)
            {
              continue;
            }
            const Transmission path = escaping(at, pixel);
            for (int c = 0; c < channels; ++c)
            {
              if (!path.Blocked && emitter.FaceIntensity[f][c] > 0.0)
              {
                emitter.Escape[c] += emitter.FaceIntensity[f][c] * pixel.SolidAngle * cosine *
                  std::exp(-path.Depth[c]);
              }
            }
          }
        }
      }
    });
}

const std::array<double, 3>& DirectLight::Scale(int node, int part) const
{
  return this->NodeScale[PartIndex(node, part)];
}

void DirectLight::Conserve(const std::vector<double>& collected)
{
  // What a cluster's receivers collect of a part of its light is its emitters' by their share of
  // that part's intensity (the part's light from the cluster is that intensity over the squared
  // distance): an emitter's light that leaves downwards is not credited with what the cluster's
  // light upwards delivered.
  const int channels = this->Emitting.GetNumberOfChannels();
  const auto weightOf = [](const Cluster& node, int part, int c)
  { return part == VolumePart ? node.Isotropic[c] : node.FaceIntensity[part][c]; };
  const auto collectedAt = [&](int n, int part, int c)
  { return collected[PartIndex(n, part) * 3 + c]; };
  using PerPart = std::array<std::array<double, 3>, LightParts>;
  this->NodeScale.assign(this->Nodes.size() * LightParts, { 1.0, 1.0, 1.0 });
  this->SmallestCorrection = 1.0;
  this->LargestCorrection = 1.0;
  bool first = true;
  const std::function<void(int, PerPart)> descend = [&](int n, PerPart perWeight)
  {
    const Cluster& node = this->Nodes[n];
    if (node.Children[0] >= 0)
    {
      for (int part = 0; part < LightParts; ++part)
      {
        for (int c = 0; c < channels; ++c)
        {
          const double weight = weightOf(node, part, c);
          perWeight[part][c] += weight > 0.0 ? collectedAt(n, part, c) / weight : 0.0;
        }
      }
      descend(node.Children[0], perWeight);
      descend(node.Children[1], perWeight);
      // The cluster's part scaled as its emitters' parts are, on average.
      for (int part = 0; part < LightParts; ++part)
      {
        for (int c = 0; c < channels; ++c)
        {
          double weighted = 0.0;
          for (int child : node.Children)
          {
            weighted += weightOf(this->Nodes[child], part, c) * this->Scale(child, part)[c];
          }
          const double weight = weightOf(node, part, c);
          this->NodeScale[PartIndex(n, part)][c] = weight > 0.0 ? weighted / weight : 1.0;
        }
      }
      return;
    }
    const Emitter& emitter = this->Emitters[node.Begin];
    for (int c = 0; c < channels; ++c)
    {
      double delivered = emitter.Escape[c];
      for (int part = 0; part < LightParts; ++part)
      {
        delivered += perWeight[part][c] * weightOf(node, part, c) + collectedAt(n, part, c);
      }
      const double scale = delivered > 0.0 ? emitter.Power[c] / delivered : 1.0;
      for (int part = 0; part < LightParts; ++part)
      {
        this->NodeScale[PartIndex(n, part)][c] = scale;
      }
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
    descend(0, PerPart{});
  }
}

bool DirectLight::Compute(const Progress& progress, const Distribution* processes)
{
  const Clock::time_point start = Clock::now();
  const Medium& medium = this->Emitting;
  const int channels = medium.GetNumberOfChannels();
  const std::size_t voxels = medium.GetNumberOfVoxels();
  const std::size_t values = voxels * channels;
  this->SourceFaces.assign(values * FaceCount, 0.0f);
  this->UnrelaxedFaces.assign(values * FaceCount, 0.0f);
  this->Radiosity.assign(values, 0.0f);
  this->IncidentRadiation.assign(values, 0.0f);
  this->AimedMeanShift.assign(values, 0.0f);
  this->AimedSecondDifferences.assign(3 * values, 0.0f);
  const bool lobes = this->Settings.ExactFirstScattering && FirstScattering::AnyLobe(medium);
  this->ArrivalDirection.assign(lobes ? 3 * values : 0, 0.0f);
  this->AbsorbedPower.assign(values, 0.0);
  this->EmittedPower.assign(values, 0.0);
  this->EscapedPower.assign(values, 0.0);
  this->FindEmitters();
  this->EscapeOfEmitters();
  this->BuildNearFieldRays();

  // Batches of receivers between progress reports: the first pass counts what every emitter and
  // cluster delivers, the second applies the conservative factors and updates the cells.
  const std::pair<std::size_t, std::size_t> own = OwnShare(processes, voxels);
  const vtkIdType first = static_cast<vtkIdType>(own.first);
  const vtkIdType last = static_cast<vtkIdType>(own.second);
  const vtkIdType batch = std::max<vtkIdType>(1, (last - first) / 32);
  // The lobes' two passes take as long as a sweep each, about as long as the direct passes.
  const double directShare = lobes ? 0.5 : 1.0;
  const auto run = [&](ReceiverPass& pass, double from, double share)
  {
    from *= directShare;
    share *= directShare;
    for (vtkIdType begin = first; begin < last; begin += batch)
    {
      const vtkIdType end = std::min<vtkIdType>(begin + batch, last);
      if (!this->Nodes.empty())
      {
        vtkSMPTools::For(begin, end, pass);
      }
      if (progress && !progress(from + share * static_cast<double>(end - first) / (last - first)))
      {
        return false;
      }
    }
    return true;
  };
  std::array<double, 3> total{};
  for (const Emitter& emitter : this->Emitters)
  {
    for (int c = 0; c < channels; ++c)
    {
      total[c] += emitter.Power[c];
    }
  }
  FixedPointSums collectedSums(
    this->Nodes.size() * LightParts * 3, std::max({ total[0], total[1], total[2] }));
  ReceiverPass counting(*this, &collectedSums);
  if (!run(counting, 0.0, 0.5))
  {
    return false;
  }
  if (processes)
  {
    collectedSums.Reduce(*processes);
  }
  std::vector<double> collected(this->Nodes.size() * LightParts * 3);
  for (std::size_t n = 0; n < collected.size(); ++n)
  {
    collected[n] = collectedSums.Get(n);
  }
  this->Conserve(collected);
  ReceiverPass shading(*this, nullptr);
  if (!run(shading, 0.5, 0.5))
  {
    return false;
  }
  for (std::size_t e = 0; e < this->Emitters.size(); ++e)
  {
    const Emitter& emitter = this->Emitters[e];
    for (int c = 0; c < channels; ++c)
    {
      this->EscapedPower[emitter.Voxel * channels + c] =
        emitter.Escape[c] * this->Scale(this->LeafOf[e], VolumePart)[c];
    }
  }
  std::vector<double> rays = { shading.CountRays() };
  if (processes)
  {
    // Each receiver's results are its own voxel's.
    const std::size_t perFace = FaceCount * channels;
    GatherShares(processes, voxels, perFace, this->SourceFaces);
    GatherShares(processes, voxels, perFace, this->UnrelaxedFaces);
    for (std::vector<float>* perVoxel : { &this->Radiosity, &this->IncidentRadiation,
           &this->AimedMeanShift })
    {
      GatherShares(processes, voxels, channels, *perVoxel);
    }
    GatherShares(processes, voxels, 3 * channels, this->AimedSecondDifferences);
    if (lobes)
    {
      GatherShares(processes, voxels, 3 * channels, this->ArrivalDirection);
    }
    GatherShares(processes, voxels, channels, this->AbsorbedPower);
    GatherShares(processes, voxels, channels, this->EmittedPower);
    processes->AllReduceSum(rays);
  }
  this->RaysPerReceiver = voxels > 0 ? rays[0] / voxels : 0.0;
  if (lobes &&
    !this->ScatterLobes([&](double f)
      { return !progress || progress(directShare + (1.0 - directShare) * f); },
      processes))
  {
    return false;
  }
  this->Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return true;
}

bool DirectLight::ScatterLobes(const Progress& progress, const Distribution* processes)
{
  FirstScattering scattering(this->Emitting, this->Tables, this->Cell);
  if (!scattering.Compute(this->SourceFaces, this->ArrivalDirection, progress, processes))
  {
    return false;
  }
  std::vector<float>().swap(this->ArrivalDirection);
  this->NumberOfLobes = scattering.GetNumberOfLobes();
  this->SmallestLobeCorrection = scattering.GetSmallestCorrection();
  this->LargestLobeCorrection = scattering.GetLargestCorrection();
  // The lobes' b leaves the relaxation's source (its light is gathered), and what the receivers
  // make of it enters.
  const std::size_t channels = static_cast<std::size_t>(this->Emitting.GetNumberOfChannels());
  const std::vector<std::uint8_t>& lobes = scattering.GetLobes();
  const std::vector<float>& scattered = scattering.GetScatteredFaces();
  for (std::size_t face = 0; face < this->SourceFaces.size(); ++face)
  {
    const std::size_t n = face / (FaceCount * channels) * channels + face % channels;
    if (lobes[n])
    {
      this->UnrelaxedFaces[face] += this->SourceFaces[face];
      this->SourceFaces[face] = 0.0f;
    }
    this->SourceFaces[face] += scattered[face];
  }
  for (std::size_t n = 0; n < lobes.size(); ++n)
  {
    this->Radiosity[n] += scattering.GetRadiosity()[n];
    this->IncidentRadiation[n] += scattering.GetIncidentRadiation()[n];
    this->AbsorbedPower[n] += scattering.GetAbsorbedPower()[n];
    this->EscapedPower[n] += scattering.GetEscapedPower()[n];
  }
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

void DirectLight::AddIncident(const std::vector<std::size_t>& receivers, SweepTally& tally) const
{
  const double volume = this->Emitting.GetVoxelVolume();
  const std::size_t channels = static_cast<std::size_t>(this->Emitting.GetNumberOfChannels());
  const auto add = [&](std::size_t voxel)
  {
    for (std::size_t n = voxel * channels; n < (voxel + 1) * channels; ++n)
    {
      tally.Incident += volume * this->IncidentRadiation[n];
    }
  };
  if (receivers.empty())
  {
    for (std::size_t voxel = 0; voxel < this->IncidentRadiation.size() / channels; ++voxel)
    {
      add(voxel);
    }
  }
  for (std::size_t voxel : receivers)
  {
    add(voxel);
  }
}

} // namespace globalcube
