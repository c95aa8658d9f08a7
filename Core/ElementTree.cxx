// SPDX-License-Identifier: BSD-3-Clause
#include "ElementTree.h"

#include "FlatSolver.h"
#include "MediumHierarchy.h"

#include <cmath>

namespace globalcube
{
namespace
{
/// The per-cell values of a level, kept like its faces.
constexpr std::vector<float> ElementLevel::*CellValues[] = { &ElementLevel::Radiosity,
  &ElementLevel::IncidentRadiation, &ElementLevel::AbsorbedPowerDensity };
constexpr int CellValueCount = sizeof(CellValues) / sizeof(CellValues[0]);
} // namespace

void ChildFaces(const float* parent, const float* emission, const float* opacity,
  unsigned onParentFaces, int channels, float* child)
{
  for (int f = 0; f < FaceCount; ++f)
  {
    for (int c = 0; c < channels; ++c)
    {
      const int n = f * channels + c;
      child[n] = (onParentFaces & (1u << f))
        ? parent[n]
        : opacity[c] * emission[n] + (1.0f - opacity[c]) * parent[n];
    }
  }
}

ElementLevel::ElementLevel(const Medium& medium, std::vector<float> emission)
  : TheMedium(medium)
  , Emission(std::move(emission))
{
  const std::size_t cells = medium.GetNumberOfVoxels();
  const std::size_t values = cells * medium.GetNumberOfChannels();
  this->State.assign(cells, ElementState::Covered);
  this->RefinedBy.assign(cells, 0);
  this->Faces.assign(values * FaceCount, 0.0f);
  this->Radiosity.assign(values, 0.0f);
  this->IncidentRadiation.assign(values, 0.0f);
  this->AbsorbedPowerDensity.assign(values, 0.0f);
}

ElementTree::ElementTree(const MediumHierarchy& media, std::vector<std::vector<float>> emission)
  : Media(media)
  , Channels(media.GetMedium(0).GetNumberOfChannels())
{
  for (int m = 0; m <= media.GetNumberOfLevels(); ++m)
  {
    this->Levels.emplace_back(media.GetMedium(m), std::move(emission[m]));
  }
  ElementLevel& top = this->Levels.back();
  std::fill(top.State.begin(), top.State.end(), ElementState::Leaf);
  top.Faces = top.Emission;
  this->CollectLeaves();
  this->Synchronise();
}

void ElementTree::SetEmission(std::vector<std::vector<float>> emission, bool ownEmissionBelow)
{
  this->OwnEmissionBelow = ownEmissionBelow;
  for (std::size_t m = 0; m < this->Levels.size(); ++m)
  {
    this->Levels[m].Emission = std::move(emission[m]);
  }
  ElementLevel& top = this->Levels.back();
  top.Faces = top.Emission;
  this->Synchronise();
}

std::array<int, 3> ElementTree::GetCoordinates(int level, std::size_t cell) const
{
  return this->Levels[level].TheMedium.Coordinates(cell);
}

void ElementTree::SplitLeaf(int level, std::size_t cell, std::uint8_t refinedBy)
{
  ElementLevel& parentLevel = this->Levels[level];
  ElementLevel& finer = this->Levels[level - 1];
  parentLevel.State[cell] = ElementState::Split;
  parentLevel.RefinedBy[cell] = refinedBy;
  const int channels = this->Channels;
  const std::array<double, 3>& h = finer.TheMedium.GetSpacing();
  const double edge = std::min({ h[0], h[1], h[2] });
  const float* parent = parentLevel.Faces.data() + cell * FaceCount * channels;
  this->ForEachChild(level, cell,
    [&](std::size_t child, unsigned onParent)
    {
      finer.State[child] = ElementState::Leaf;
      float opacity[3];
      for (int c = 0; c < channels; ++c)
      {
        opacity[c] = static_cast<float>(-std::expm1(
          -static_cast<double>(finer.TheMedium.Extinction[child * channels + c]) * edge));
      }
      ChildFaces(parent, finer.Emission.data() + child * FaceCount * channels, opacity, onParent,
        channels, finer.Faces.data() + child * FaceCount * channels);
    });
}

void ElementTree::CollectLeaves()
{
  this->LeafCount = 0;
  for (ElementLevel& level : this->Levels)
  {
    level.Leaves.clear();
    for (std::size_t cell = 0; cell < level.State.size(); ++cell)
    {
      if (level.State[cell] == ElementState::Leaf)
      {
        level.Leaves.push_back(cell);
      }
    }
    level.FirstLeaf = this->LeafCount;
    this->LeafCount += level.Leaves.size();
  }
}

void ElementTree::Synchronise()
{
  const int channels = this->Channels;
  const int top = this->GetTopLevel();
  for (int m = 1; m <= top; ++m)
  {
    ElementLevel& level = this->Levels[m];
    const ElementLevel& finer = this->Levels[m - 1];
    for (std::size_t cell = 0; cell < level.State.size(); ++cell)
    {
      if (level.State[cell] != ElementState::Split)
      {
        continue;
      }
      double faces[FaceCount * 3] = {};
      int onFace[FaceCount] = {};
      double means[CellValueCount][3] = {};
      int children = 0;
      this->ForEachChild(m, cell,
        [&](std::size_t child, unsigned onParent)
        {
          ++children;
          for (int f = 0; f < FaceCount; ++f)
          {
            if (!(onParent & (1u << f)))
            {
              continue;
            }
            ++onFace[f];
            for (int c = 0; c < channels; ++c)
            {
              faces[f * channels + c] += finer.Faces[(child * FaceCount + f) * channels + c];
            }
          }
          for (int v = 0; v < CellValueCount; ++v)
          {
            for (int c = 0; c < channels; ++c)
            {
              means[v][c] += (finer.*CellValues[v])[child * channels + c];
            }
          }
        });
      for (int f = 0; f < FaceCount; ++f)
      {
        for (int c = 0; c < channels; ++c)
        {
          level.Faces[(cell * FaceCount + f) * channels + c] =
            static_cast<float>(faces[f * channels + c] / onFace[f]);
        }
      }
      for (int v = 0; v < CellValueCount; ++v)
      {
        for (int c = 0; c < channels; ++c)
        {
          (level.*CellValues[v])[cell * channels + c] = static_cast<float>(means[v][c] / children);
        }
      }
    }
  }
  for (int m = top; m >= 1; --m)
  {
    const ElementLevel& level = this->Levels[m];
    ElementLevel& finer = this->Levels[m - 1];
    for (std::size_t cell = 0; cell < level.State.size(); ++cell)
    {
      if (level.State[cell] == ElementState::Split)
      {
        continue;
      }
      this->ForEachChild(m, cell,
        [&](std::size_t child, unsigned)
        {
          const std::size_t from = cell * FaceCount * channels;
          const std::size_t to = child * FaceCount * channels;
          std::copy_n(level.Faces.begin() + from, FaceCount * channels, finer.Faces.begin() + to);
          for (int n = 0; this->OwnEmissionBelow && n < FaceCount * channels; ++n)
          {
            finer.Faces[to + n] = std::max(
              0.0f, finer.Faces[to + n] - level.Emission[from + n] + finer.Emission[to + n]);
          }
          for (const auto values : CellValues)
          {
            std::copy_n((level.*values).begin() + cell * channels, channels,
              (finer.*values).begin() + child * channels);
          }
        });
    }
  }
}

void ElementTree::UnpackLeafFaces(const std::vector<float>& packed)
{
  const std::size_t width = FaceCount * this->Channels;
  for (ElementLevel& level : this->Levels)
  {
    for (std::size_t n = 0; n < level.Leaves.size(); ++n)
    {
      std::copy_n(packed.begin() + (level.FirstLeaf + n) * width, width,
        level.Faces.begin() + level.Leaves[n] * width);
    }
  }
  this->Synchronise();
}

HierarchyLevel ElementTree::Describe(int level) const
{
  const ElementLevel& cells = this->Levels[level];
  HierarchyLevel out;
  out.Extent = cells.TheMedium.GetExtent();
  out.Spacing = cells.TheMedium.GetSpacing();
  out.IsLeaf.resize(cells.State.size());
  std::transform(cells.State.begin(), cells.State.end(), out.IsLeaf.begin(),
    [](ElementState state) { return static_cast<std::uint8_t>(state == ElementState::Leaf); });
  out.RefinedBy = cells.RefinedBy;
  out.Radiosity = cells.Radiosity;
  return out;
}

} // namespace globalcube
