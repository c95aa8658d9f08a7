// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MultiLevelRay.h
 * The walk of a multi-level gather's ray (docs/method.md §3b): the pixel's traversal template
 * through the voxels of the near field, then the cells of each coarse level of a GatherPyramid
 * over the distances its schedule gives that level, a cone-like march whose steps per ray grow
 * with the logarithm of the grid's size. The CPU sweep composites it, the transport balance
 * walks it backwards.
 */
#ifndef globalcube_MultiLevelRay_h
#define globalcube_MultiLevelRay_h

#include "GatherPyramid.h"
#include "VoxelTraversal.h"

#include <cmath>
#include <limits>

namespace globalcube
{

/// A ray of a multi-level gather in world coordinates (the grid's corner at 0).
struct CoarseRay
{
  std::array<double, 3> Origin;
  const std::array<double, 3>& Direction; ///< unit vector
  const std::array<double, 3>& Inverse;   ///< 1 / Direction (infinite along a zero component)

  /**
   * The index along axis @p a of the cell of edge @p size that holds the point at distance
   * @p t; on a plane between two cells, the one the ray travels into. Positions inside the grid
   * are not negative, so truncation is the floor (and needs no library call).
   */
  int CellAlong(int a, double t, double inverseSize) const
  {
    const double x = (this->Origin[a] + t * this->Direction[a]) * inverseSize;
    int cell = static_cast<int>(x);
    cell -= cell > x ? 1 : 0;
    cell -= this->Direction[a] < 0.0 && cell == x ? 1 : 0;
    return cell;
  }
  /// The distance at which the ray reaches plane @p plane (a coordinate) across axis @p a.
  double Reach(int a, double plane) const { return (plane - this->Origin[a]) * this->Inverse[a]; }
};

/// The distance at which @p ray leaves the cell of @p level that holds its point at distance @p t.
inline double CellExit(const GatherPyramid::Level& level, const CoarseRay& ray, double t)
{
  double exit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (ray.Direction[a] != 0.0)
    {
      const int cell = ray.CellAlong(a, t, level.InverseSize[a]);
      const int plane = ray.Direction[a] > 0.0 ? cell + 1 : cell;
      exit = std::min(exit, ray.Reach(a, plane * level.Size[a]));
    }
  }
  return exit;
}

/**
 * Where a multi-level ray leaves level @p m (0: the voxels) of @p pyramid: the boundary of the
 * level-(m + 1) cell in which it reaches the distance level m + 1 starts at, so that every coarse
 * cell is crossed from face to face, as its transmittances and radiances are integrated.
 */
inline double LevelExit(const GatherPyramid& pyramid, int m, const CoarseRay& ray)
{
  if (m >= pyramid.GetNumberOfLevels())
  {
    return std::numeric_limits<double>::infinity();
  }
  const GatherPyramid::Level& above = pyramid.GetLevel(m + 1);
  return CellExit(above, ray, above.Start);
}

/**
 * The axes (bit a: axis a) across which @p ray, at distance @p t on a boundary of the voxels
 * (@p voxels, level 0 of a pyramid), enters the next voxel: those whose voxel planes it is on
 * (GatherSchedule::OnPlane). Found from the position, not from the walk's crossings, so that a
 * ray through an edge or a corner enters across all its planes however round-off orders them.
 */
inline std::uint32_t EnteredAxes(const CoarseRay& ray, const GatherPyramid::Level& voxels, double t)
{
  std::uint32_t mask = 0;
  for (int a = 0; a < 3; ++a)
  {
    // Positions inside the grid are not negative: the nearest plane by truncation.
    const double x = (ray.Origin[a] + t * ray.Direction[a]) * voxels.InverseSize[a];
    const double nearest = static_cast<double>(static_cast<long>(x + 0.5));
    if (ray.Direction[a] != 0.0 && std::fabs(x - nearest) < GatherSchedule::OnPlane)
    {
      mask |= 1u << a;
    }
  }
  return mask;
}

/// The state of a walk through the cells of one level: a 3D DDA along a CoarseRay.
struct CellWalk
{
  int At[3];       ///< the cell's index along each axis
  double Next[3];  ///< the distance at which the ray leaves it across each axis
  double Delta[3]; ///< a cell's length along the ray across each axis
  std::ptrdiff_t Cell = 0;

  /// The cell of @p level that holds @p ray's point at distance @p t; false where that lies on
  /// the grid's boundary (no cell).
  bool Start(
    const GatherPyramid::Level& level, const CoarseRay& ray, const PixelWalk& walk, double t)
  {
    constexpr double Never = std::numeric_limits<double>::infinity();
    this->Cell = 0;
    for (int a = 0; a < 3; ++a)
    {
      this->At[a] = ray.CellAlong(a, t, level.InverseSize[a]);
      if (this->At[a] < 0 || this->At[a] >= level.Extent[a])
      {
        return false;
      }
      this->Cell += this->At[a] * level.Stride[a];
      const int sign = walk.Sign[a];
      this->Next[a] = sign == 0
        ? Never
        : ray.Reach(a, (sign > 0 ? this->At[a] + 1 : this->At[a]) * level.Size[a]);
      this->Delta[a] = sign == 0 ? Never : level.Size[a] * std::fabs(ray.Inverse[a]);
    }
    return true;
  }

  double Exit() const { return std::min(this->Next[0], std::min(this->Next[1], this->Next[2])); }

  /**
   * Step into the next cell, across the axes whose boundary the ray reaches by @p exit (Exit, and
   * a walk's GatherSchedule::GrazingChord beyond: the planes of an edge or a corner are crossed
   * together however round-off orders them); false where the ray leaves the grid there (round-off
   * may put the grid's boundary a little behind the last cell's). @p intoParent gets whether the
   * ray enters a new cell of the level above.
   */
  bool Cross(
    const GatherPyramid::Level& level, const PixelWalk& walk, double exit, bool& intoParent)
  {
    intoParent = false;
    for (int a = 0; a < 3; ++a)
    {
      if (this->Next[a] <= exit)
      {
        const int sign = walk.Sign[a];
        this->At[a] += sign;
        if (this->At[a] < 0 || this->At[a] >= level.Extent[a])
        {
          return false;
        }
        this->Cell += sign * level.Stride[a];
        this->Next[a] += this->Delta[a];
        intoParent = intoParent || (this->At[a] & 1) == (sign > 0 ? 0 : 1);
      }
    }
    return true;
  }

  /// The same ray's walk through the cells of @p parent, the level above, from where it is.
  void Up(const GatherPyramid::Level& parent, const PixelWalk& walk)
  {
    this->Cell = 0;
    for (int a = 0; a < 3; ++a)
    {
      // The parent's boundary ahead is the child's where the child is the parent's far half.
      const bool farHalf = (this->At[a] & 1) == (walk.Sign[a] > 0 ? 1 : 0);
      this->Next[a] += walk.Sign[a] != 0 && !farHalf ? this->Delta[a] : 0.0;
      this->Delta[a] *= 2.0;
      this->At[a] >>= 1;
      this->Cell += this->At[a] * parent.Stride[a];
    }
  }
};

template <class VisitVoxel, class VisitCell>
bool WalkSpan(const GatherPyramid& pyramid, const PixelWalk& walk, const CoarseRay& ray, int m,
  double t, double end, VisitVoxel& visitVoxel, VisitCell& visitCell, long& steps);

/**
 * Visit cell @p cell of level @p m (0: a voxel) from distance @p t to @p stop along @p ray: a
 * voxel by @p visitVoxel(q, chord, share) (WalkRay's, with the shares of the faces it enters by,
 * EnteredAxes), a split cell as its children (WalkSpan), a coarse cell by
 * @p visitCell(m, cell, chord). Counts the visits in @p steps; returns false where a visit
 * stopped the walk.
 */
template <class VisitVoxel, class VisitCell>
bool VisitLevelCell(const GatherPyramid& pyramid, const PixelWalk& walk, const CoarseRay& ray,
  int m, std::ptrdiff_t cell, double t, double stop, VisitVoxel& visitVoxel, VisitCell& visitCell,
  long& steps)
{
  const GatherPyramid::Level& level = pyramid.GetLevel(m);
  if (m == 0)
  {
    ++steps;
    return visitVoxel(
      cell, static_cast<float>(stop - t), walk.EntryShare[EnteredAxes(ray, level, t)]);
  }
  if (level.Split[static_cast<std::size_t>(cell)])
  {
    return WalkSpan(pyramid, walk, ray, m - 1, t, stop, visitVoxel, visitCell, steps);
  }
  ++steps;
  return visitCell(m, cell, static_cast<float>(stop - t));
}

/**
 * Walk @p ray through the cells of level @p m (0: the voxels) of @p pyramid from distance @p t
 * to distance @p end, each cell as VisitLevelCell does but those it only grazes
 * (GatherSchedule::GrazingChord). Returns false where a visit stopped the walk.
 */
template <class VisitVoxel, class VisitCell>
bool WalkSpan(const GatherPyramid& pyramid, const PixelWalk& walk, const CoarseRay& ray, int m,
  double t, double end, VisitVoxel& visitVoxel, VisitCell& visitCell, long& steps)
{
  const GatherPyramid::Level& level = pyramid.GetLevel(m);
  CellWalk cells;
  if (!cells.Start(level, ray, walk, t))
  {
    return true; // on the grid's boundary
  }
  for (;;)
  {
    const double exit = cells.Exit();
    const double stop = std::min(exit, end);
    if (stop - t > pyramid.GetGrazingChord() &&
      !VisitLevelCell(pyramid, walk, ray, m, cells.Cell, t, stop, visitVoxel, visitCell, steps))
    {
      return false;
    }
    t = stop;
    bool intoParent = false;
    if (exit >= end || !cells.Cross(level, walk, exit + pyramid.GetGrazingChord(), intoParent))
    {
      return true;
    }
  }
}

/**
 * Walk the coarse levels of @p pyramid along @p ray from distance @p from on (a boundary of a
 * level-1 cell), visiting as VisitLevelCell does but the cells it only grazes; level m goes on
 * until the ray, beyond the distance level m + 1 starts at, enters a new level-(m + 1) cell
 * (counted from the first cell visited, through the cells grazed since the last), and level
 * m + 1 goes on from there. Returns the voxels and cells visited.
 */
template <class VisitVoxel, class VisitCell>
long WalkCells(const GatherPyramid& pyramid, const PixelWalk& walk, const CoarseRay& ray,
  double from, VisitVoxel& visitVoxel, VisitCell& visitCell)
{
  constexpr double Never = std::numeric_limits<double>::infinity();
  const std::array<double, 3>& h = pyramid.GetSpacing();
  const std::array<int, 3>& voxels = pyramid.GetVoxelExtent();
  const int levels = pyramid.GetNumberOfLevels();
  // Where the ray leaves the grid: the cells at its far boundaries may cover fewer voxels than a
  // whole cell, so the ray stops there, not at a cell's boundary.
  double leave = Never;
  for (int a = 0; a < 3; ++a)
  {
    if (ray.Direction[a] != 0.0)
    {
      leave = std::min(leave, ray.Reach(a, ray.Direction[a] > 0.0 ? voxels[a] * h[a] : 0.0));
    }
  }
  int m = 1;
  const GatherPyramid::Level* level = &pyramid.GetLevel(m);
  double up = m < levels ? pyramid.GetLevel(m + 1).Start : Never;
  double t = from;
  CellWalk cells;
  if (!cells.Start(*level, ray, walk, t))
  {
    return 0; // on the grid's boundary
  }
  long steps = 0;
  bool visited = false;   // a cell of the walk
  bool newParent = false; // entered since the last cell visited
  for (;;)
  {
    const double exit = cells.Exit();
    const double stop = std::min(exit, leave);
    if (stop - t > pyramid.GetGrazingChord())
    {
      if (!VisitLevelCell(pyramid, walk, ray, m, cells.Cell, t, stop, visitVoxel, visitCell, steps))
      {
        return steps;
      }
      visited = true;
      newParent = false;
    }
    t = stop;
    bool intoParent = false;
    if (exit >= leave || !cells.Cross(*level, walk, exit + pyramid.GetGrazingChord(), intoParent))
    {
      return steps;
    }
    newParent = newParent || (intoParent && visited);
    if (newParent && t >= up)
    {
      newParent = false;
      ++m;
      level = &pyramid.GetLevel(m);
      up = m < levels ? pyramid.GetLevel(m + 1).Start : Never;
      cells.Up(*level, walk);
    }
  }
}

/**
 * Walk the ray of pixel @p k from receiver @p ijk (index @p receiver) as WalkRay does, where
 * @p pyramid (may be null: single-level) has coarse levels only through the near field, to its
 * LevelExit: the voxel the ray leaves it in is visited with its chord cut there (a voxel's
 * boundary, but for round-off; not where the cut leaves it a grazing chord,
 * GatherSchedule::GrazingChord), and WalkCells goes on from there. @p visitVoxel and @p ahead are
 * WalkRay's, @p visitCell WalkCells'. Returns the voxels and cells visited.
 */
template <class VisitVoxel, class VisitCell, class Ahead>
long WalkLevels(const CubeTables& tables, int k, const PixelWalk& walk,
  const std::array<int, 3>& ijk, const std::array<int, 3>& extent, std::size_t receiver,
  const GatherPyramid* pyramid, VisitVoxel&& visitVoxel, VisitCell&& visitCell, Ahead&& ahead)
{
  if (!pyramid || pyramid->GetNumberOfLevels() == 0)
  {
    return WalkRay(tables, k, walk, ijk, extent, receiver, visitVoxel, ahead);
  }
  const std::array<double, 3>& h = pyramid->GetSpacing();
  const CoarseRay ray = { { (ijk[0] + 0.5) * h[0], (ijk[1] + 0.5) * h[1], (ijk[2] + 0.5) * h[2] },
    tables.GetPixel(k).Direction, walk.InverseDirection };
  const double nearField = LevelExit(*pyramid, 0, ray);
  double t = tables.GetReceiverExit(k);
  bool beyond = false;
  long grazed = 0; // the voxel at the near field's end, counted by WalkRay but not visited
  const long steps = WalkRay(
    tables, k, walk, ijk, extent, receiver,
    [&](std::ptrdiff_t q, float chord, const std::array<float, 3>& share)
    {
      if (t + chord < nearField)
      {
        t += chord;
        return visitVoxel(q, chord, share);
      }
      const float rest = static_cast<float>(nearField - t);
      grazed = rest <= pyramid->GetGrazingChord() ? 1 : 0;
      beyond = grazed != 0 || visitVoxel(q, rest, share);
      return false;
    },
    ahead);
  if (!beyond)
  {
    return steps;
  }
  return steps - grazed + WalkCells(*pyramid, walk, ray, nearField, visitVoxel, visitCell);
}

/// What a multi-level ray composites beyond its near field: the coarse levels and the radiances
/// their cells show (no pyramid: the ray is single-level).
struct CoarseView
{
  const GatherPyramid* Pyramid = nullptr;
  const GatherPyramid::Radiance* Radiance = nullptr;
};

/**
 * Composite the ray of pixel @p k from receiver @p ijk as CompositeRay does, and beyond the near
 * field the cells of @p coarse: a cell crossed with chord s along a pixel of face shares w_a
 * attenuates by exp(-s sum_a w_a kappa_a) and shows sum_a w_a M_SourceFace_a.
 */
template <int Channels>
inline void CompositeMultiLevelRay(const CubeTables& tables, int k, const PixelWalk& walk,
  const std::array<int, 3>& ijk, const std::array<int, 3>& extent, std::size_t receiver,
  const float* extinction, const float* faces, const CoarseView& coarse, RayResult<Channels>& ray)
{
  const CubePixel& pixel = tables.GetPixel(k);
  const int faceOffset[3] = { pixel.SourceFace[0] * Channels, pixel.SourceFace[1] * Channels,
    pixel.SourceFace[2] * Channels };
  const float cellShare[3] = { static_cast<float>(pixel.FaceShare[0]),
    static_cast<float>(pixel.FaceShare[1]), static_cast<float>(pixel.FaceShare[2]) };
  // The ray's state in locals, not in @p ray: stores there could alias the faces' and the
  // extinctions' loads, and keep the walk from holding it in registers.
  float radiance[Channels];
  float transmittance[Channels];
  for (int c = 0; c < Channels; ++c)
  {
    radiance[c] = 0.0f;
    transmittance[c] = 1.0f;
  }
  const auto add = [&radiance, &transmittance](int c, float through, float shown)
  {
    radiance[c] += transmittance[c] * (1.0f - through) * shown;
    transmittance[c] *= through;
    return transmittance[c] == 0.0f;
  };
  ray.Steps = WalkLevels(
    tables, k, walk, ijk, extent, receiver, coarse.Pyramid,
    [&](std::ptrdiff_t q, float chord, const std::array<float, 3>& share)
    {
      const float* sigma = extinction + q * Channels;
      const float* face = faces + q * FaceCount * Channels;
      bool blocked = true;
      for (int c = 0; c < Channels; ++c)
      {
        const float shown = share[0] * face[faceOffset[0] + c] +
          share[1] * face[faceOffset[1] + c] + share[2] * face[faceOffset[2] + c];
        blocked = add(c, ExpNegative(sigma[c] * chord), shown) && blocked;
      }
      return !blocked;
    },
    [&](int m, std::ptrdiff_t cell, float chord)
    {
      const GatherPyramid::Level& level = coarse.Pyramid->GetLevel(m);
      const float* kappa = level.Depth.data() + cell * 3 * Channels;
      const float* face =
        (*coarse.Radiance)[static_cast<std::size_t>(m - 1)].data() + cell * FaceCount * Channels;
      bool blocked = true;
      for (int c = 0; c < Channels; ++c)
      {
        float depth = 0.0f;
        float shown = 0.0f;
        for (int a = 0; a < 3; ++a)
        {
          if (cellShare[a] != 0.0f)
          {
            depth += cellShare[a] * kappa[a * Channels + c];
            shown += cellShare[a] * face[faceOffset[a] + c];
          }
        }
        blocked = add(c, ExpNegative(depth * chord), shown) && blocked;
      }
      return !blocked;
    },
    [](std::ptrdiff_t) {});
  for (int c = 0; c < Channels; ++c)
  {
    ray.Radiance[c] = radiance[c];
    ray.Transmittance[c] = transmittance[c];
  }
}

} // namespace globalcube

#endif
