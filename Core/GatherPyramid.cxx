// SPDX-License-Identifier: BSD-3-Clause
#include "GatherPyramid.h"

#include "CubeTables.h"
#include "HaarPyramid.h"
#include "Medium.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace globalcube
{
namespace
{
/// The voxels that cell @p i of a level of @p scale voxels per cell covers along an axis of
/// @p voxels voxels.
int Covered(int i, int scale, int voxels)
{
  return std::min(scale, voxels - i * scale);
}

/**
 * Calls @p column(parent, a, front, back, weight) for every cell of a level of @p parentExtent
 * cells, every axis a and every column along a of its children on the level below
 * (@p childExtent cells of @p childScale voxels, on a grid of @p voxels voxels): the child at the
 * column's lower end along a (front), the one above it (back; -1 where there is none) and the
 * column's share of the parent's cross-section across a.
 */
template <class Column>
void ForEachColumn(const std::array<int, 3>& parentExtent, const std::array<int, 3>& childExtent,
  int childScale, const std::array<int, 3>& voxels, Column&& column)
{
  const std::ptrdiff_t stride[3] = { 1, childExtent[0],
    static_cast<std::ptrdiff_t>(childExtent[0]) * childExtent[1] };
  std::size_t parent = 0;
  int cell[3];
  for (cell[2] = 0; cell[2] < parentExtent[2]; ++cell[2])
  {
    for (cell[1] = 0; cell[1] < parentExtent[1]; ++cell[1])
    {
      for (cell[0] = 0; cell[0] < parentExtent[0]; ++cell[0], ++parent)
      {
        int count[3];
        int width[3][2] = { { 0, 0 }, { 0, 0 }, { 0, 0 } };
        std::ptrdiff_t first = 0;
        for (int a = 0; a < 3; ++a)
        {
          const int low = 2 * cell[a];
          count[a] = low + 1 < childExtent[a] ? 2 : 1;
          for (int d = 0; d < count[a]; ++d)
          {
            width[a][d] = Covered(low + d, childScale, voxels[a]);
          }
          first += low * stride[a];
        }
        for (int a = 0; a < 3; ++a)
        {
          const int b = (a + 1) % 3;
          const int c = (a + 2) % 3;
          double area = 0.0;
          for (int db = 0; db < count[b]; ++db)
          {
            for (int dc = 0; dc < count[c]; ++dc)
            {
              area += static_cast<double>(width[b][db]) * width[c][dc];
            }
          }
          for (int db = 0; db < count[b]; ++db)
          {
            for (int dc = 0; dc < count[c]; ++dc)
            {
              const std::ptrdiff_t front = first + db * stride[b] + dc * stride[c];
              const std::ptrdiff_t back = count[a] == 2 ? front + stride[a] : -1;
              column(parent, a, front, back, width[b][db] * width[c][dc] / area);
            }
          }
        }
      }
    }
  }
}

/// The opacity 1 - exp(-sigma h) of a voxel along an edge of length @p h.
double VoxelOpacity(float sigma, double h)
{
  return std::isinf(sigma) ? 1.0 : -std::expm1(-static_cast<double>(sigma) * h);
}
} // namespace

GatherPyramid::GatherPyramid(const Medium& medium, int resolution, const GatherSchedule& schedule)
  : TheMedium(medium)
  , Channels(medium.GetNumberOfChannels())
  , Spacing(medium.GetSpacing())
  , VoxelExtent(medium.GetExtent())
{
  const int levels =
    std::min(schedule.Levels - 1, HaarPyramid::GetMaximumLevels(this->VoxelExtent));
  const double largestEdge =
    std::max(this->Spacing[0], std::max(this->Spacing[1], this->Spacing[2]));
  const double nearField =
    std::max(resolution / schedule.Footprint, GatherSchedule::NearestCoarse) * largestEdge;
  const std::size_t channels = static_cast<std::size_t>(this->Channels);
  Level voxels;
  voxels.Extent = this->VoxelExtent;
  voxels.Stride = { 1, voxels.Extent[0],
    static_cast<std::ptrdiff_t>(voxels.Extent[0]) * voxels.Extent[1] };
  for (int a = 0; a < 3; ++a)
  {
    voxels.Size[a] = this->Spacing[a];
    voxels.InverseSize[a] = 1.0 / this->Spacing[a];
  }
  this->Levels.push_back(voxels);
  // Per cell of the level below: bit 0, it holds a voxel that blocks; bit 1, one that does not.
  constexpr std::uint8_t Blocks = 1;
  constexpr std::uint8_t Clear = 2;
  const double thinnest = std::min(this->Spacing[0], std::min(this->Spacing[1], this->Spacing[2]));
  this->GrazingChord = GatherSchedule::GrazingChord * thinnest;
  std::vector<std::uint8_t> kinds(medium.GetNumberOfVoxels());
  for (std::size_t v = 0; v < kinds.size(); ++v)
  {
    bool blocks = false;
    for (std::size_t c = 0; c < channels; ++c)
    {
      blocks =
        blocks || medium.Extinction[v * channels + c] * thinnest >= GatherSchedule::BlockingDepth;
    }
    kinds[v] = blocks ? Blocks : Clear;
  }
  for (int m = 1; m <= levels; ++m)
  {
    Level level;
    level.Scale = 1 << m;
    for (int a = 0; a < 3; ++a)
    {
      level.Extent[a] = (this->VoxelExtent[a] + level.Scale - 1) / level.Scale;
      level.Size[a] = level.Scale * this->Spacing[a];
      level.InverseSize[a] = 1.0 / level.Size[a];
    }
    level.Stride = { 1, level.Extent[0],
      static_cast<std::ptrdiff_t>(level.Extent[0]) * level.Extent[1] };
    level.Start = nearField * std::ldexp(1.0, m - 1);
    const std::size_t cells = level.GetNumberOfCells();
    level.Opacity.assign(cells * 3 * channels, 0.0);
    std::vector<std::uint8_t> parentKinds(cells, 0);
    const Level& child = this->GetLevel(m - 1);
    ForEachColumn(level.Extent, child.Extent, child.Scale, this->VoxelExtent,
      [&](std::size_t parent, int a, std::ptrdiff_t front, std::ptrdiff_t back, double weight)
      {
        // Every child is in one column along x.
        if (a == 0)
        {
          parentKinds[parent] |= kinds[static_cast<std::size_t>(front)];
          parentKinds[parent] |= back < 0 ? 0 : kinds[static_cast<std::size_t>(back)];
        }
        for (int c = 0; c < this->Channels; ++c)
        {
          const double near = this->ChildOpacity(m - 1, front, a, c);
          const double far = back < 0 ? 0.0 : this->ChildOpacity(m - 1, back, a, c);
          level.Opacity[(parent * 3 + a) * channels + c] += weight * (near + (1.0 - near) * far);
        }
      });
    level.Depth.resize(level.Opacity.size());
    std::size_t cell = 0;
    int at[3];
    for (at[2] = 0; at[2] < level.Extent[2]; ++at[2])
    {
      for (at[1] = 0; at[1] < level.Extent[1]; ++at[1])
      {
        for (at[0] = 0; at[0] < level.Extent[0]; ++at[0], ++cell)
        {
          for (int a = 0; a < 3; ++a)
          {
            const double length =
              Covered(at[a], level.Scale, this->VoxelExtent[a]) * this->Spacing[a];
            for (std::size_t c = 0; c < channels; ++c)
            {
              const std::size_t n = (cell * 3 + a) * channels + c;
              const double opacity = level.Opacity[n];
              level.Depth[n] = opacity >= 1.0 ? std::numeric_limits<float>::infinity()
                                              : static_cast<float>(-std::log1p(-opacity) / length);
            }
          }
        }
      }
    }
    level.Split.resize(cells);
    std::transform(parentKinds.begin(), parentKinds.end(), level.Split.begin(),
      [](std::uint8_t kind) { return kind == (Blocks | Clear) ? 1 : 0; });
    kinds = std::move(parentKinds);
    this->Levels.push_back(std::move(level));
  }
}

double GatherPyramid::ChildOpacity(int m, std::ptrdiff_t child, int a, int c) const
{
  const std::size_t channels = static_cast<std::size_t>(this->Channels);
  if (m == 0)
  {
    return VoxelOpacity(
      this->TheMedium.Extinction[static_cast<std::size_t>(child) * channels + c], this->Spacing[a]);
  }
  return this->GetLevel(m).Opacity[(static_cast<std::size_t>(child) * 3 + a) * channels + c];
}

template <class Composite>
void GatherPyramid::ForEachComposite(int m, Composite&& composite) const
{
  const Level& child = this->GetLevel(m - 1);
  ForEachColumn(this->GetLevel(m).Extent, child.Extent, child.Scale, this->VoxelExtent,
    [&](std::size_t parent, int a, std::ptrdiff_t front, std::ptrdiff_t back, double weight)
    {
      for (int c = 0; c < this->Channels; ++c)
      {
        const double frontOpacity = this->ChildOpacity(m - 1, front, a, c);
        const double backOpacity = back < 0 ? 0.0 : this->ChildOpacity(m - 1, back, a, c);
        for (int side = 0; side < 2; ++side)
        {
          // Face 2a is seen by rays travelling towards +a: the lower child is in front.
          const bool backFirst = side == 1 && back >= 0;
          composite(parent, 2 * a + side, c, weight, backFirst ? back : front,
            backFirst ? backOpacity : frontOpacity, backFirst ? front : back,
            backFirst ? frontOpacity : backOpacity);
        }
      }
    });
}

double GatherPyramid::FaceOpacity(int m, std::size_t n) const
{
  // n = (cell * FaceCount + f) * channels + c; the opacity of f's axis.
  const std::size_t channels = static_cast<std::size_t>(this->Channels);
  const std::size_t cell = n / (FaceCount * channels);
  const int axis = static_cast<int>(n / channels % FaceCount) / 2;
  return this->GetLevel(m).Opacity[(cell * 3 + axis) * channels + n % channels];
}

void GatherPyramid::Show(const float* shown, Radiance& radiance) const
{
  const std::size_t channels = static_cast<std::size_t>(this->Channels);
  radiance.resize(static_cast<std::size_t>(this->GetNumberOfLevels()));
  // Level m composites the light L_f of level m - 1 (of the voxels: (1 - T_a) S_f); every level
  // holds L_f until the next is built from it, then M_f = L_f / (1 - T_a).
  for (int m = 1; m <= this->GetNumberOfLevels(); ++m)
  {
    std::vector<float>& light = radiance[static_cast<std::size_t>(m - 1)];
    light.assign(this->GetLevel(m).GetNumberOfCells() * FaceCount * channels, 0.0f);
    const auto childLight = [&](std::ptrdiff_t child, int f, int c, double opacity) -> double
    {
      const std::size_t n = (static_cast<std::size_t>(child) * FaceCount + f) * channels + c;
      return m == 1 ? opacity * shown[n] : radiance[static_cast<std::size_t>(m - 2)][n];
    };
    this->ForEachComposite(m,
      [&](std::size_t parent, int f, int c, double weight, std::ptrdiff_t near, double nearOpacity,
        std::ptrdiff_t far, double farOpacity)
      {
        double column = childLight(near, f, c, nearOpacity);
        if (far >= 0)
        {
          column += (1.0 - nearOpacity) * childLight(far, f, c, farOpacity);
        }
        light[(parent * FaceCount + f) * channels + c] += static_cast<float>(weight * column);
      });
  }
  for (int m = 1; m <= this->GetNumberOfLevels(); ++m)
  {
    std::vector<float>& light = radiance[static_cast<std::size_t>(m - 1)];
    for (std::size_t n = 0; n < light.size(); ++n)
    {
      const double opacity = this->FaceOpacity(m, n);
      light[n] = opacity > 0.0 ? static_cast<float>(light[n] / opacity) : 0.0f;
    }
  }
}

void GatherPyramid::ShowTransposed(
  const std::vector<std::vector<double>>& weights, std::vector<double>& collection) const
{
  const std::size_t channels = static_cast<std::size_t>(this->Channels);
  // The weights of the light L_f of level m, from the top: its own gathers' (weights / (1 - T_a))
  // and what the levels above it composited of it.
  std::vector<double> above;
  for (int m = this->GetNumberOfLevels(); m >= 1; --m)
  {
    const std::vector<double>& own = weights[static_cast<std::size_t>(m - 1)];
    std::vector<double> light(own.size(), 0.0);
    for (std::size_t n = 0; n < own.size(); ++n)
    {
      const double opacity = this->FaceOpacity(m, n);
      light[n] = (opacity > 0.0 ? own[n] / opacity : 0.0) + (above.empty() ? 0.0 : above[n]);
    }
    std::vector<double> below;
    if (m > 1)
    {
      below.assign(this->GetLevel(m - 1).GetNumberOfCells() * FaceCount * channels, 0.0);
    }
    // The transpose of childLight in Show: the voxels' light is (1 - T_a) S_f.
    const auto add = [&](std::ptrdiff_t child, int f, int c, double opacity, double value)
    {
      const std::size_t n = (static_cast<std::size_t>(child) * FaceCount + f) * channels + c;
      if (m == 1)
      {
        collection[n] += opacity * value;
      }
      else
      {
        below[n] += value;
      }
    };
    this->ForEachComposite(m,
      [&](std::size_t parent, int f, int c, double weight, std::ptrdiff_t near, double nearOpacity,
        std::ptrdiff_t far, double farOpacity)
      {
        const double seen = weight * light[(parent * FaceCount + f) * channels + c];
        add(near, f, c, nearOpacity, seen);
        if (far >= 0)
        {
          add(far, f, c, farOpacity, (1.0 - nearOpacity) * seen);
        }
      });
    above = std::move(below);
  }
}

std::size_t GatherPyramid::EstimateMemory(const Medium& medium, const GatherSchedule& schedule)
{
  if (schedule.Levels <= 1)
  {
    return 0;
  }
  // The levels together hold at most an eighth of the voxels, and one seventh with the partial
  // cells at the far boundaries; per cell and channel 3 depths, 3 opacities and the 6 radiances
  // of one Show.
  const std::size_t cells = medium.GetNumberOfVoxels() / 7 + 1;
  const std::size_t perCell = 3 * sizeof(float) + 3 * sizeof(double) + FaceCount * sizeof(float);
  return cells * static_cast<std::size_t>(medium.GetNumberOfChannels()) * perCell;
}

} // namespace globalcube
