// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VoxelTraversal.h
 * The gather along one pixel of a global cube: front-to-back compositing of the voxels a ray from
 * the receiver's centre crosses, walking the pixel's precomputed traversal template (exact voxel
 * traversal: every chord is the ray's true path length through that voxel).
 */
#ifndef globalcube_VoxelTraversal_h
#define globalcube_VoxelTraversal_h

#include "CubeTables.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>

namespace globalcube
{

/**
 * exp(-x) for x >= 0 (x may be +infinity) in single precision, relative error below 2e-7:
 * 2^t = 2^round(t) 2^f with f in [-0.5, 0.5] and a degree-6 polynomial for 2^f (Cephes' exp2f).
 * The compositing loop's exponential, one per voxel step, in place of the library expf.
 */
inline float ExpNegative(float x)
{
  if (!(x < 87.0f))
  {
    return 0.0f;
  }
  const float t = -x * 1.44269504088896341f;
  // Round to nearest by the float addition of 1.5 * 2^23 (no libm call, exact for |t| < 2^22).
  const float whole = (t + 12582912.0f) - 12582912.0f;
  const float f = t - whole;
  float p = 1.535336188319500e-4f;
  p = p * f + 1.339887440266574e-3f;
  p = p * f + 9.618437357674640e-3f;
  p = p * f + 5.550332471162809e-2f;
  p = p * f + 2.402264791363012e-1f;
  p = p * f + 6.931472028550421e-1f;
  p = p * f + 1.0f;
  // 2^whole by building the exponent bits (whole is in [-126, 0] here).
  const std::int32_t bits = (static_cast<std::int32_t>(whole) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof(scale));
  return p * scale;
}

/// What a pixel's ray needs beyond its template: grid strides per axis mask and the step budget.
struct PixelWalk
{
  std::array<std::ptrdiff_t, 8> MaskStride; ///< linear index change for each axis mask
  std::array<int, 3> Sign;                  ///< -1, 0, +1: direction of travel per axis
  /// 1 / the pixel's direction, per axis (infinite along a zero component).
  std::array<double, 3> InverseDirection;
  /// For each axis mask, the weight of each axis's source face: the ray enters a voxel through the
  /// faces it crosses, and light from that voxel reaches the receiver through those faces. Over the
  /// many rays that hit a voxel this realises the projected-area weighting of eq. 30.
  std::array<std::array<float, 3>, 8> EntryShare;
};

/// Result of one ray, per channel: gathered radiance and transmittance to the grid boundary.
template <int Channels>
struct RayResult
{
  float Radiance[Channels];
  float Transmittance[Channels];
  long Steps;
};

/// Steps ahead of the walk at which WalkRay announces the voxel it will visit.
constexpr int WalkLookahead = 6;

/**
 * Walk the ray of pixel @p k from receiver @p ijk (voxel index @p receiver) through the voxels it
 * crosses, in order: @p visit(q, chord, share) gets each voxel's index, its chord and the weights
 * of the source faces the ray enters it by (PixelWalk::EntryShare), and returns false to stop.
 * @p ahead(q) gets, before each visit, the index the ray reaches WalkLookahead steps later if it
 * stays in the grid's rows (it may lie outside the grid), so that the caller can fetch that
 * voxel's data early: the steps' addresses follow no stride a cache predicts. Returns the number
 * of voxels visited.
 */
template <class Visit, class Ahead>
inline long WalkRay(const CubeTables& tables, int k, const PixelWalk& walk,
  const std::array<int, 3>& ijk, const std::array<int, 3>& extent, std::size_t receiver,
  Visit&& visit, Ahead&& ahead)
{
  int remaining[3];
  for (int a = 0; a < 3; ++a)
  {
    remaining[a] =
      walk.Sign[a] > 0 ? extent[a] - 1 - ijk[a] : (walk.Sign[a] < 0 ? ijk[a] : INT_MAX);
  }
  const TraversalStep* step = tables.GetTemplate(k);
  const TraversalStep* const last = step + tables.GetTemplateLength(k);
  std::ptrdiff_t q = static_cast<std::ptrdiff_t>(receiver);
  const TraversalStep* lead = step;
  std::ptrdiff_t leadVoxel = q;
  for (int s = 0; s < WalkLookahead && lead != last; ++s, ++lead)
  {
    leadVoxel += walk.MaskStride[lead->AxisMask];
  }
  long steps = 0;
  for (; step != last; ++step)
  {
    if (lead != last)
    {
      leadVoxel += walk.MaskStride[lead->AxisMask];
      ++lead;
      ahead(leadVoxel);
    }
    const std::uint32_t mask = step->AxisMask;
    remaining[0] -= static_cast<int>(mask & 1u);
    remaining[1] -= static_cast<int>((mask >> 1) & 1u);
    remaining[2] -= static_cast<int>((mask >> 2) & 1u);
    if ((remaining[0] | remaining[1] | remaining[2]) < 0)
    {
      break;
    }
    q += walk.MaskStride[mask];
    ++steps;
    if (!visit(q, step->Chord, walk.EntryShare[mask]))
    {
      break;
    }
  }
  return steps;
}

/// WalkRay without looking ahead.
template <class Visit>
inline long WalkRay(const CubeTables& tables, int k, const PixelWalk& walk,
  const std::array<int, 3>& ijk, const std::array<int, 3>& extent, std::size_t receiver,
  Visit&& visit)
{
  return WalkRay(
    tables, k, walk, ijk, extent, receiver, std::forward<Visit>(visit), [](std::ptrdiff_t) {});
}

/**
 * Bring record @p q of @p data (@p count records of @p stride values) into the cache for writing,
 * ahead of a walk that adds to it: WalkRay's announced voxel, clamped into the records, as it may
 * lie outside the grid. A walk that scatters into per-voxel sums waits on those writes' cache
 * misses otherwise; a gather's reads need no such help (they issue ahead by themselves).
 */
template <class T>
inline void FetchForWriting(T* data, std::ptrdiff_t q, std::size_t count, std::size_t stride)
{
  const std::size_t record = std::min(static_cast<std::size_t>(q), count - 1);
  __builtin_prefetch(data + record * stride, 1);
}

/// The walk of pixel @p pixel on a grid of @p extent voxels.
inline PixelWalk MakePixelWalk(const CubePixel& pixel, const std::array<int, 3>& extent)
{
  PixelWalk walk{};
  const std::array<std::ptrdiff_t, 3> stride = { 1, extent[0],
    static_cast<std::ptrdiff_t>(extent[0]) * extent[1] };
  for (int a = 0; a < 3; ++a)
  {
    walk.Sign[a] = pixel.Direction[a] > 0.0 ? 1 : (pixel.Direction[a] < 0.0 ? -1 : 0);
    walk.InverseDirection[a] = 1.0 / pixel.Direction[a];
  }
  for (std::uint32_t mask = 0; mask < 8; ++mask)
  {
    std::ptrdiff_t offset = 0;
    for (int a = 0; a < 3; ++a)
    {
      if (mask & (1u << a))
      {
        offset += walk.Sign[a] * stride[a];
      }
    }
    walk.MaskStride[mask] = offset;
    double total = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      total += (mask & (1u << a)) ? pixel.FaceShare[a] : 0.0;
    }
    for (int a = 0; a < 3; ++a)
    {
      walk.EntryShare[mask][a] =
        (mask & (1u << a)) && total > 0.0 ? static_cast<float>(pixel.FaceShare[a] / total) : 0.0f;
    }
  }
  return walk;
}

} // namespace globalcube

#endif
