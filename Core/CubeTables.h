// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CubeTables.h
 * The precomputed correction tables of the global cube (paper §3.2; docs/method.md §2).
 *
 * Around every receiving voxel the global cube places six 90-degree frusta of R x R pixels. Every
 * pixel is one ray from the voxel's centre. Everything that depends only on the pixel and the voxel
 * shape -- the ray direction, its solid angle (distance correction), the projected area of a voxel
 * seen along it and the share of each visible face in that area (directional and positional
 * corrections), and the exact sequence of voxel boundaries the ray crosses (its traversal template)
 * -- is the same for every receiver and is computed once here.
 */
#ifndef globalcube_CubeTables_h
#define globalcube_CubeTables_h

#include <array>
#include <cstdint>
#include <vector>

namespace globalcube
{

/// Faces of a voxel: index 2*axis + (positive side ? 1 : 0), i.e. -x, +x, -y, +y, -z, +z.
constexpr int FaceCount = 6;

/// One pixel of the global cube: a ray leaving the receiver's centre.
struct CubePixel
{
  std::array<double, 3> Direction; ///< unit vector, world coordinates
  double SolidAngle;               ///< normalised so that all pixels sum to 4 pi
  double ProjectedArea;            ///< A_perp: area of a voxel's shadow along Direction
  double MeanChord;                ///< V / A_perp: mean chord of a voxel along Direction
  /// Three-point Gauss quadrature of the chord-length distribution of a voxel along Direction
  /// (exact for moments 0..5; fewer points along degenerate directions, with zero weights for the
  /// rest): the collision probability of a beam is 1 - sum_j w_j exp(-sigma s_j).
  std::array<double, 3> ChordNode;
  std::array<double, 3> ChordWeight;
  /// Share |d_a| A_a / A_perp of the face normal to axis a in the projected area (eq. 30).
  std::array<double, 3> FaceShare;
  /// Receiving faces: the face of the receiver each share belongs to, 2a + (d_a > 0).
  std::array<std::uint8_t, 3> ReceivingFace;
  /// Axes (bit a: axis a) of the face or faces the pixel's ray leaves the receiver by.
  std::uint32_t ExitMask;
  /// Source faces: the face of a voxel further along the ray that looks back at the receiver.
  std::array<std::uint8_t, 3> SourceFace;
};

/// One voxel boundary crossing of a ray template: the axes stepped (bit a set: axis a) and the
/// chord of the voxel entered. Crossings through an edge or a corner step several axes at once, so
/// no zero-length chord is ever produced.
struct TraversalStep
{
  float Chord;
  std::uint32_t AxisMask;
};

/**
 * The tables for one frame-buffer size R and one voxel shape (spacing).
 */
class CubeTables
{
public:
  /**
   * Build the tables. @p resolution is R (>= 1), @p spacing the voxel edge lengths (> 0),
   * @p extent the voxel counts of the grid (bounds the traversal templates).
   */
  CubeTables(
    int resolution, const std::array<double, 3>& spacing, const std::array<int, 3>& extent);

  int GetResolution() const { return this->Resolution; }
  /// A number no other CubeTables of this process has: a key for caches of per-table values.
  std::uint64_t GetIdentity() const { return this->Identity; }
  int GetNumberOfPixels() const { return static_cast<int>(this->Pixels.size()); }
  const CubePixel& GetPixel(int k) const { return this->Pixels[k]; }
  const std::vector<CubePixel>& GetPixels() const { return this->Pixels; }
  double GetVoxelVolume() const { return this->VoxelVolume; }
  const std::array<double, 3>& GetSpacing() const { return this->Spacing; }
  /// Half-chord of the receiver itself along pixel k (the ray starts at its centre).
  double GetReceiverExit(int k) const { return this->ReceiverExit[k]; }

  /// Traversal template of pixel k: the crossings after the receiver, in order.
  const TraversalStep* GetTemplate(int k) const
  {
    return this->Steps.data() + this->TemplateOffset[k];
  }
  int GetTemplateLength(int k) const
  {
    return static_cast<int>(this->TemplateOffset[k + 1] - this->TemplateOffset[k]);
  }

private:
  std::uint64_t Identity;
  int Resolution;
  std::array<double, 3> Spacing;
  double VoxelVolume;
  std::vector<CubePixel> Pixels;
  std::vector<double> ReceiverExit;
  std::vector<TraversalStep> Steps;
  std::vector<std::size_t> TemplateOffset;
};

} // namespace globalcube

#endif
