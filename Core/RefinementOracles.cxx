// SPDX-License-Identifier: BSD-3-Clause
#include "RefinementOracles.h"

#include "ElementTree.h"
#include "MediumHierarchy.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace globalcube
{
namespace
{
/// The largest minus the smallest face value of the leaves (@p emitters: also emitting ones).
std::array<double, 3> FaceRange(const ElementTree& tree, bool emitters)
{
  const int channels = tree.GetNumberOfChannels();
  std::array<double, 3> low = { INFINITY, INFINITY, INFINITY };
  std::array<double, 3> high = { -INFINITY, -INFINITY, -INFINITY };
  for (int m = 0; m <= tree.GetTopLevel(); ++m)
  {
    const ElementLevel& level = tree.GetLevel(m);
    const std::vector<float>& emission = level.TheMedium.Emission;
    for (std::size_t cell : level.Leaves)
    {
      const auto own = emission.begin() + cell * channels;
      if (!emitters && std::any_of(own, own + channels, [](float e) { return e > 0.0f; }))
      {
        continue;
      }
      for (int n = 0; n < FaceCount * channels; ++n)
      {
        const double value = level.Faces[cell * FaceCount * channels + n];
        low[n % channels] = std::min(low[n % channels], value);
        high[n % channels] = std::max(high[n % channels], value);
      }
    }
  }
  std::array<double, 3> range = { 0.0, 0.0, 0.0 };
  for (int c = 0; c < channels; ++c)
  {
    range[c] = high[c] - low[c];
  }
  return range;
}
} // namespace

StaticOracle::StaticOracle(
  const MediumHierarchy& media, double emissionThreshold, double opacityThreshold)
  : Media(media)
  , EmissionThreshold(emissionThreshold)
  , OpacityThreshold(opacityThreshold)
{
}

bool StaticOracle::Selects(int level, std::size_t cell) const
{
  return this->Media.GetOpacityDetail(level, cell) > this->OpacityThreshold ||
    this->Media.GetEmissionDetail(level, cell) > this->EmissionThreshold;
}

std::array<double, 3> RadiosityRange(const ElementTree& tree)
{
  std::array<double, 3> range = FaceRange(tree, false);
  if (!(range[0] >= 0.0))
  {
    range = FaceRange(tree, true);
  }
  return range;
}

DynamicOracle::DynamicOracle(const ElementTree& tree, double radiosityThreshold)
  : Tree(tree)
  , RadiosityThreshold(radiosityThreshold)
  , Range(RadiosityRange(tree))
{
}

bool DynamicOracle::Selects(int level, std::size_t cell) const
{
  const ElementLevel& cells = this->Tree.GetLevel(level);
  const int channels = this->Tree.GetNumberOfChannels();
  const std::array<int, 3>& extent = cells.TheMedium.GetExtent();
  const std::array<int, 3> ijk = this->Tree.GetCoordinates(level, cell);
  const std::size_t stride[3] = { 1, static_cast<std::size_t>(extent[0]),
    static_cast<std::size_t>(extent[0]) * extent[1] };
  const float* own = cells.Faces.data() + cell * FaceCount * channels;
  for (int c = 0; c < channels; ++c)
  {
    const double limit = this->RadiosityThreshold * this->Range[c];
    double low = INFINITY;
    double high = -INFINITY;
    for (int f = 0; f < FaceCount; ++f)
    {
      const double value = own[f * channels + c];
      low = std::min(low, value);
      high = std::max(high, value);
      const int axis = f / 2;
      const bool plus = f % 2 == 1;
      if (plus ? ijk[axis] + 1 < extent[axis] : ijk[axis] > 0)
      {
        const std::size_t neighbour = plus ? cell + stride[axis] : cell - stride[axis];
        const double across = cells.Faces[(neighbour * FaceCount + (f ^ 1)) * channels + c];
        if (std::fabs(value - across) > limit)
        {
          return true;
        }
      }
    }
    if (high - low > limit)
    {
      return true;
    }
  }
  return false;
}

std::size_t RefineLeaves(
  ElementTree& tree, int stage, const StaticOracle& staticOracle, double radiosityThreshold)
{
  const int top = tree.GetTopLevel();
  // The dynamic oracle's choice on the light the last relaxation left: the children that the
  // pass creates change the faces their neighbours are compared with.
  std::vector<std::vector<std::size_t>> dynamic(top + 1);
  {
    const DynamicOracle dynamicOracle(tree, radiosityThreshold);
    for (int m = stage + 1; m <= top; ++m)
    {
      for (std::size_t cell : tree.GetLevel(m).Leaves)
      {
        if (dynamicOracle.Selects(m, cell))
        {
          dynamic[m].push_back(cell);
        }
      }
    }
  }
  std::size_t count = 0;
  for (int m = top; m > stage; --m)
  {
    const std::vector<ElementState>& state = tree.GetLevel(m).State;
    auto selected = dynamic[m].begin();
    for (std::size_t cell = 0; cell < state.size(); ++cell)
    {
      if (state[cell] != ElementState::Leaf)
      {
        continue;
      }
      std::uint8_t by = staticOracle.Selects(m, cell) ? StaticOracle::Flag : 0;
      while (selected != dynamic[m].end() && *selected < cell)
      {
        ++selected;
      }
      if (selected != dynamic[m].end() && *selected == cell)
      {
        by |= DynamicOracle::Flag;
      }
      if (by != 0)
      {
        tree.SplitLeaf(m, cell, by);
        ++count;
      }
    }
  }
  if (count > 0)
  {
    tree.CollectLeaves();
  }
  return count;
}

} // namespace globalcube
