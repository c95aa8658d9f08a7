// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GatherPyramid.h
 * The coarse levels of the multi-level gather (docs/method.md §3b): beyond a near field a pixel's
 * ray samples cells of 2^m x 2^m x 2^m voxels that represent transport, not averages.
 *
 * A coarse cell is seen along the six directions of the cube's faces (the "anisotropic voxels" of
 * voxel cone tracing). Per axis a it holds the mean transmittance T_a of its columns along a (the
 * mean of each column's product of voxel transmittances), as the optical depth per unit length
 * kappa_a = -ln T_a / l_a over the cell's length l_a; per face f (axis a) the light L_f its
 * columns composite front to back towards a viewer on f's side, as the mean radiance per unit
 * opacity M_f = L_f / (1 - T_a). Level m is built from level m - 1 by the same compositing of its
 * 2 x 2 x 2 children, pair by pair along each axis, weighted by the cross-sections the pairs
 * cover (a cell at the far boundary covers only the voxels that exist).
 *
 * A cell is split where it holds both voxels that block (optical thickness across their smallest
 * edge at least BlockingDepth) and voxels that do not: its mean transmittance would let a ray
 * that passes beside a wall be shadowed by it, and its radiances would show the light behind a
 * wall to a ray in front of it. A ray walks a split cell's children instead, down to the voxels,
 * so that a wall or an opaque box blocks a multi-level ray exactly where it blocks the voxels'.
 * A uniform medium with uniform faces gives kappa_a = sigma_t and M_f = S_f, so a coarse step
 * composites what the voxels would.
 *
 * The transmittances depend on the medium only; the radiances are linear in the faces the gathers
 * see, rebuilt after every load of faces (Show), and ShowTransposed is their transpose (the
 * transport balance's backward pass walks the same cells).
 */
#ifndef globalcube_GatherPyramid_h
#define globalcube_GatherPyramid_h

#include "Settings.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace globalcube
{
class Medium;

/// Which levels a multi-level gather samples, and from where.
struct GatherSchedule
{
  /// Levels of cells a ray samples, the voxels counted: 1 is the single-level gather.
  int Levels = defaults::GatherLevels;
  /**
   * How many pixel footprints wide a coarse cell is where a ray starts to sample it: level m
   * (cells of 2^m voxels) from the distance at which a pixel of the cube, 2 d / R wide at
   * distance d, is 2^m / Footprint voxels wide; never nearer than NearestCoarse voxels.
   */
  double Footprint = defaults::GatherFootprint;
  /// The near field in voxels: a receiver's nearest neighbours are always sampled as voxels.
  static constexpr double NearestCoarse = 2.0;
  /// The optical thickness from which a voxel blocks (GatherPyramid: split cells).
  static constexpr double BlockingDepth = 1.0;
  /**
   * A crossing of a cell shorter than this (of the smallest voxel edge) grazes it and is not
   * composited: a ray through a cell's edge or corner crosses its planes at one point, which a walk
   * in float precision (the OpenGL backend's) resolves as crossings a round-off apart, and the cell
   * between them may block. The cell the ray enters next is entered across the planes the ray is
   * on there (OnPlane).
   */
  static constexpr double GrazingChord = 1e-3;
  /// A ray's position within this (of a voxel's edge) of a voxel plane is on that plane.
  static constexpr double OnPlane = 1e-3;
};

class GatherPyramid
{
public:
  /**
   * The coarse levels of @p medium for the pixels of R = @p resolution: up to
   * schedule.Levels - 1 of them, fewer where a level's cell covers the whole grid.
   */
  GatherPyramid(const Medium& medium, int resolution, const GatherSchedule& schedule);
  GatherPyramid(const GatherPyramid&) = delete;
  GatherPyramid& operator=(const GatherPyramid&) = delete;

  /// One coarse level.
  struct Level
  {
    int Scale = 1;                           ///< voxels along a cell's edge, 2^m
    std::array<int, 3> Extent = { 0, 0, 0 }; ///< cells per axis
    /// A whole cell's edges (world units) and their inverses.
    std::array<double, 3> Size = { 0.0, 0.0, 0.0 };
    std::array<double, 3> InverseSize = { 0.0, 0.0, 0.0 };
    std::array<std::ptrdiff_t, 3> Stride = { 0, 0, 0 };
    /// From this distance to the receiver's centre (world units) rays sample this level, until
    /// the next level's (MultiLevelRay.h).
    double Start = 0.0;
    /// Per cell: whether it is split (walked as its children).
    std::vector<std::uint8_t> Split;
    /// Per cell, axis and channel ((cell * 3 + a) * channels + c): kappa_a, and the opacity
    /// 1 - T_a in double precision (a thin cell's 1 - T_a is far below a float's resolution of 1).
    std::vector<float> Depth;
    std::vector<double> Opacity;

    std::size_t GetNumberOfCells() const
    {
      return static_cast<std::size_t>(this->Extent[0]) * this->Extent[1] * this->Extent[2];
    }
  };

  /// Coarse levels (1 .. GetNumberOfLevels()); none: the gather is single-level.
  int GetNumberOfLevels() const { return static_cast<int>(this->Levels.size()) - 1; }
  /// Level @p m; level 0 is the voxels (Scale 1, no Split, Depth, Opacity or Start).
  const Level& GetLevel(int m) const { return this->Levels[static_cast<std::size_t>(m)]; }
  int GetNumberOfChannels() const { return this->Channels; }
  const std::array<double, 3>& GetSpacing() const { return this->Spacing; }
  const std::array<int, 3>& GetVoxelExtent() const { return this->VoxelExtent; }
  /// GatherSchedule::GrazingChord in world units.
  double GetGrazingChord() const { return this->GrazingChord; }

  /// Per coarse level (index m - 1), per cell, face and channel ((cell * 6 + f) * channels + c):
  /// the radiances M_f the rays see.
  using Radiance = std::vector<std::vector<float>>;
  /// The radiances of every level from @p shown, the voxels' faces as the gathers see them.
  void Show(const float* shown, Radiance& radiance) const;
  /**
   * The transpose of Show: @p weights, per level like Radiance, the cross-sections with which the
   * gathers collect each coarse radiance, added to @p collection, the cross-sections of the
   * voxels' faces ((voxel * 6 + f) * channels + c).
   */
  void ShowTransposed(
    const std::vector<std::vector<double>>& weights, std::vector<double>& collection) const;

  /// Bytes the pyramid and one Radiance take for @p medium with @p schedule (an upper bound).
  static std::size_t EstimateMemory(const Medium& medium, const GatherSchedule& schedule);

private:
  /// The opacity 1 - T_a of child @p child (of level @p m, voxel where m is 0) along axis @p a.
  double ChildOpacity(int m, std::ptrdiff_t child, int a, int c) const;
  /// The opacity of face value @p n's axis on level @p m ((cell * 6 + f) * channels + c).
  double FaceOpacity(int m, std::size_t n) const;
  /**
   * Calls @p composite(parent, f, c, weight, near, nearOpacity, far, farOpacity) for every cell
   * of level @p m, face f, channel c and column of its children along f's axis: the column's share
   * of the cell's cross-section, its child nearer a viewer on f's side and the one behind it (-1
   * where there is none), with their opacities along the axis. Show composites these pairs,
   * ShowTransposed walks them backwards.
   */
  template <class Composite>
  void ForEachComposite(int m, Composite&& composite) const;

  const Medium& TheMedium;
  int Channels = 1;
  std::array<double, 3> Spacing = { 1.0, 1.0, 1.0 };
  std::array<int, 3> VoxelExtent = { 0, 0, 0 };
  double GrazingChord = 0.0;
  std::vector<Level> Levels; ///< the voxels first
};

} // namespace globalcube

#endif
