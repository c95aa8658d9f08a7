// SPDX-License-Identifier: BSD-3-Clause
#include "HaarPyramid.h"

#include <algorithm>
#include <stdexcept>

namespace globalcube
{
namespace
{
/// Pair weights along one axis: the widths of the two halves of a parent cell (0: no half).
struct PairWeights
{
  double First;
  double Second;
};

/**
 * Apply @p transform to every pair of the 2 x 2 x 2 group @p v (index a + 2 b + 4 c) along the
 * axis @p axisBit, in place: (v[low], v[high]) with the axis bit clear in low and set in high.
 * Where the second half does not exist (weight 0) there is no pair, and v[high] is 0.
 */
template <typename Transform>
void TransformPairs(double* v, int axisBit, const PairWeights& w, Transform&& transform)
{
  for (int low = 0; low < 8; ++low)
  {
    if (low & axisBit)
    {
      continue;
    }
    const int high = low | axisBit;
    if (w.Second == 0.0)
    {
      v[high] = 0.0;
    }
    else
    {
      transform(v[low], v[high]);
    }
  }
}

/// Analysis: the weighted average to the first position, the difference to the second.
void Analyse(double* v, int axisBit, const PairWeights& w)
{
  TransformPairs(v, axisBit, w,
    [&w](double& first, double& second)
    {
      const double average = (w.First * first + w.Second * second) / (w.First + w.Second);
      second = first - average;
      first = average;
    });
}

/// Synthesis: the inverse of Analyse.
void Synthesise(double* v, int axisBit, const PairWeights& w)
{
  TransformPairs(v, axisBit, w,
    [&w](double& average, double& difference)
    {
      const double first = average + difference;
      difference = average - difference * w.First / w.Second;
      average = first;
    });
}
} // namespace

int HaarPyramid::GetMaximumLevels(const std::array<int, 3>& extent)
{
  int levels = 0;
  while ((1 << levels) < std::max({ extent[0], extent[1], extent[2] }))
  {
    ++levels;
  }
  return levels;
}

int HaarPyramid::GetCellWidth(int level, int axis, int index) const
{
  const int width = 1 << level;
  return std::max(0, std::min(width, this->FineExtent[axis] - index * width));
}

/// One 2 x 2 x 2 group of level m - 1 under a cell of level m.
struct HaarPyramid::Group
{
  std::size_t Parent;                  ///< the cell at level m
  std::array<std::size_t, 8> Children; ///< the children at level m - 1 (index a + 2 b + 4 c)
  std::array<bool, 8> Present;         ///< whether each child exists
  std::array<PairWeights, 3> Weights;  ///< the widths of the halves along each axis
};

template <typename Visit>
void HaarPyramid::ForEachGroup(int m, Visit&& visit) const
{
  const std::array<int, 3>& coarse = this->Extents[m];
  const std::array<int, 3>& fine = this->Extents[m - 1];
  Group group;
  for (int k = 0; k < coarse[2]; ++k)
  {
    for (int j = 0; j < coarse[1]; ++j)
    {
      for (int i = 0; i < coarse[0]; ++i)
      {
        const std::array<int, 3> cell = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          group.Weights[a] = { static_cast<double>(this->GetCellWidth(m - 1, a, 2 * cell[a])),
            static_cast<double>(this->GetCellWidth(m - 1, a, 2 * cell[a] + 1)) };
        }
        group.Parent = (static_cast<std::size_t>(k) * coarse[1] + j) * coarse[0] + i;
        for (int child = 0; child < 8; ++child)
        {
          const int x = 2 * i + (child & 1);
          const int y = 2 * j + ((child >> 1) & 1);
          const int z = 2 * k + ((child >> 2) & 1);
          group.Present[child] = x < fine[0] && y < fine[1] && z < fine[2];
          group.Children[child] = (static_cast<std::size_t>(z) * fine[1] + y) * fine[0] + x;
        }
        visit(group);
      }
    }
  }
}

HaarPyramid::HaarPyramid(
  const std::vector<float>& values, const std::array<int, 3>& extent, int channels, int levels)
  : Channels(channels)
  , FineExtent(extent)
{
  if (levels < 0 || levels > GetMaximumLevels(extent))
  {
    throw std::invalid_argument("HierarchyLevels must be between 0 and " +
      std::to_string(GetMaximumLevels(extent)) + " for this grid");
  }
  this->Extents.push_back(extent);
  this->Lowpass.push_back(values);
  this->Details.emplace_back();
  for (int m = 1; m <= levels; ++m)
  {
    const std::array<int, 3>& fine = this->Extents.back();
    const std::array<int, 3> coarse = { (fine[0] + 1) / 2, (fine[1] + 1) / 2, (fine[2] + 1) / 2 };
    const std::size_t cells = static_cast<std::size_t>(coarse[0]) * coarse[1] * coarse[2];
    this->Extents.push_back(coarse);
    std::vector<float> lowpass(cells * channels);
    std::vector<float> details(cells * DetailTypes * channels);
    const std::vector<float>& children = this->Lowpass.back();
    this->ForEachGroup(m,
      [&](const Group& group)
      {
        for (int c = 0; c < channels; ++c)
        {
          double v[8];
          for (int child = 0; child < 8; ++child)
          {
            v[child] = group.Present[child] ? children[group.Children[child] * channels + c] : 0.0;
          }
          Analyse(v, 1, group.Weights[0]);
          Analyse(v, 2, group.Weights[1]);
          Analyse(v, 4, group.Weights[2]);
          lowpass[group.Parent * channels + c] = static_cast<float>(v[0]);
          for (int type = 1; type < 8; ++type)
          {
            details[(group.Parent * DetailTypes + type - 1) * channels + c] =
              static_cast<float>(v[type]);
          }
        }
      });
    this->Lowpass.push_back(std::move(lowpass));
    this->Details.push_back(std::move(details));
  }
}

std::vector<float> HaarPyramid::Synthesize() const
{
  std::vector<float> current = this->Lowpass.back();
  const int channels = this->Channels;
  for (int m = this->GetNumberOfLevels(); m >= 1; --m)
  {
    const std::array<int, 3>& fine = this->Extents[m - 1];
    std::vector<float> children(static_cast<std::size_t>(fine[0]) * fine[1] * fine[2] * channels);
    const std::vector<float>& details = this->Details[m];
    this->ForEachGroup(m,
      [&](const Group& group)
      {
        for (int c = 0; c < channels; ++c)
        {
          double v[8];
          v[0] = current[group.Parent * channels + c];
          for (int type = 1; type < 8; ++type)
          {
            v[type] = details[(group.Parent * DetailTypes + type - 1) * channels + c];
          }
          Synthesise(v, 4, group.Weights[2]);
          Synthesise(v, 2, group.Weights[1]);
          Synthesise(v, 1, group.Weights[0]);
          for (int child = 0; child < 8; ++child)
          {
            if (group.Present[child])
            {
              children[group.Children[child] * channels + c] = static_cast<float>(v[child]);
            }
          }
        }
      });
    current = std::move(children);
  }
  return current;
}

} // namespace globalcube
