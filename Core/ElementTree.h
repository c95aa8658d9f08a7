// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ElementTree.h
 * The elements of the hierarchical global cube (paper §4, docs/method.md §7c): an octree over
 * the levels of a MediumHierarchy whose leaves are the receivers. A cell of level m >= 1 has as
 * children the cells of level m - 1 inside it (MediumHierarchy::Parent): eight, or fewer at the
 * far boundary of a grid whose extent is not a power of two.
 *
 * Every level keeps face values and per-cell outputs for all of its cells, so that the receivers
 * of any level gather the scene as that level represents it: in a leaf its own values, in a split
 * cell those averaged over its children, in a covered cell those of the leaf that covers it
 * (Synchronise).
 */
#ifndef globalcube_ElementTree_h
#define globalcube_ElementTree_h

#include "CubeTables.h"
#include "Medium.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace globalcube
{
class MediumHierarchy;
struct HierarchyLevel;

/**
 * The faces a child starts from when its parent splits, by an over operation (paper eq. 33): a
 * face on the parent's surface (bit f of @p onParentFaces) keeps the parent's value, so the power
 * leaving the parent is unchanged and no energy is added; a face between siblings shows the
 * child's own emission (@p emission, its Q e) over the parent's light along that face,
 * alpha Q e + (1 - alpha) S_parent,f with the child's opacity alpha across itself. An opaque
 * child inside an opaque parent thus starts dark, as it ends. Values [face * channels + c].
 */
void ChildFaces(const float* parent, const float* emission, const float* opacity,
  unsigned onParentFaces, int channels, float* child);

/// What a cell of a level is.
enum class ElementState : std::uint8_t
{
  Covered, ///< inside a coarser leaf
  Leaf,    ///< a receiving element
  Split    ///< refined: its children are leaves or split
};

/// One level of the tree: the state of its cells and the values they show the receivers.
struct ElementLevel
{
  /// Every cell of @p medium covered, showing nothing; @p emission as Emission.
  ElementLevel(const Medium& medium, std::vector<float> emission);

  const Medium& TheMedium; ///< the medium as this level represents it
  std::vector<ElementState> State;
  std::vector<std::uint8_t> RefinedBy; ///< the oracles that split a cell (HierarchyLevel)
  std::vector<std::size_t> Leaves;     ///< ascending
  std::size_t FirstLeaf = 0;           ///< index of Leaves[0] among the leaves of all levels
  /// Q e of every cell, [(cell * FaceCount + face) * channels + channel].
  std::vector<float> Emission;
  /// The face values the receivers gather, as Emission.
  std::vector<float> Faces;
  /// Per cell and channel, kept like Faces.
  std::vector<float> Radiosity;
  std::vector<float> IncidentRadiation;
  std::vector<float> AbsorbedPowerDensity;
};

class ElementTree
{
public:
  /**
   * The tree over @p media (which must outlive it) with every cell of the top level a leaf that
   * shows its emission. @p emission holds the Emission of every level (EmissionFaces with that
   * level's cell model).
   */
  ElementTree(const MediumHierarchy& media, std::vector<std::vector<float>> emission);

  /**
   * Replace the Emission of every level by @p emission (as the constructor takes it) while
   * nothing is refined: the top level's leaves then show it. With @p ownEmissionBelow, a leaf's
   * values repeated in the cells it covers (Synchronise) carry each cell's own Emission in place
   * of the leaf's: for a first-collision source (DirectLight.h), exact per voxel where the
   * scattered light is smooth.
   */
  void SetEmission(std::vector<std::vector<float>> emission, bool ownEmissionBelow = false);

  /// The coarsest level, M (level 0: the voxels).
  int GetTopLevel() const { return static_cast<int>(this->Levels.size()) - 1; }
  int GetNumberOfChannels() const { return this->Channels; }
  const MediumHierarchy& GetMedia() const { return this->Media; }
  const ElementLevel& GetLevel(int level) const { return this->Levels[level]; }
  /// A level's values, for the sweeps to update; its states change only through SplitLeaf.
  ElementLevel& GetLevel(int level) { return this->Levels[level]; }
  /// The leaves of all levels, as of the last CollectLeaves.
  std::size_t GetNumberOfLeaves() const { return this->LeafCount; }

  /// The (i, j, k) of cell @p cell on the grid of level @p level.
  std::array<int, 3> GetCoordinates(int level, std::size_t cell) const;

  /**
   * Visits every child of @p cell at level @p level >= 1: visit(child index, on-parent faces),
   * bit f of the latter set where the child lies on the side of its parent that face f looks out
   * of (a parent with one child along an axis has it on both sides).
   */
  template <typename Visit>
  void ForEachChild(int level, std::size_t cell, Visit&& visit) const;

  /**
   * Makes the children of leaf @p cell at level @p level >= 1 leaves, each starting from the
   * leaf's faces (ChildFaces), and records @p refinedBy for the cell. The leaf lists are stale
   * until CollectLeaves.
   */
  void SplitLeaf(int level, std::size_t cell, std::uint8_t refinedBy);
  /// Lists the leaves of every level, in order of level, then cell.
  void CollectLeaves();
  /**
   * Averages the values of split cells from their children (a face of the parent from its
   * children's faces on that side: the light that leaves the parent there), level by level
   * upwards, then repeats every leaf's values in the cells it covers, downwards (SetEmission).
   */
  void Synchronise();

  /**
   * Per-face values of every leaf, [(leaf * FaceCount + face) * channels + channel] in leaf order
   * (by level, then by cell), from the per-cell vector @p of(level) returns for each level (laid
   * out as ElementLevel::Faces).
   */
  template <typename PerLevel>
  std::vector<float> PackLeaves(PerLevel&& of) const;
  /// The leaves' Faces from @p packed (PackLeaves' layout), then every level synchronised.
  void UnpackLeafFaces(const std::vector<float>& packed);

  /// Level @p level as a run reports it (the filter's output port 1).
  HierarchyLevel Describe(int level) const;

private:
  const MediumHierarchy& Media;
  const int Channels;
  std::vector<ElementLevel> Levels;
  std::size_t LeafCount = 0;
  bool OwnEmissionBelow = false; ///< SetEmission
};

template <typename Visit>
void ElementTree::ForEachChild(int level, std::size_t cell, Visit&& visit) const
{
  const std::array<int, 3> ijk = this->GetCoordinates(level, cell);
  const std::array<int, 3>& fine = this->Levels[level - 1].TheMedium.GetExtent();
  for (int offset = 0; offset < 8; ++offset)
  {
    std::array<int, 3> child;
    unsigned onParent = 0;
    for (int a = 0; a < 3; ++a)
    {
      const int high = (offset >> a) & 1;
      child[a] = 2 * ijk[a] + high;
      const bool alone = 2 * ijk[a] + 1 >= fine[a];
      onParent |= (high || alone ? 2u : 0u) << (2 * a); // the + face
      onParent |= (!high ? 1u : 0u) << (2 * a);         // the - face
    }
    if (child[0] < fine[0] && child[1] < fine[1] && child[2] < fine[2])
    {
      visit(
        (static_cast<std::size_t>(child[2]) * fine[1] + child[1]) * fine[0] + child[0], onParent);
    }
  }
}

template <typename PerLevel>
std::vector<float> ElementTree::PackLeaves(PerLevel&& of) const
{
  const std::size_t width = FaceCount * this->Channels;
  std::vector<float> packed(this->LeafCount * width);
  for (int m = 0; m <= this->GetTopLevel(); ++m)
  {
    const ElementLevel& level = this->Levels[m];
    const std::vector<float>& values = of(m);
    for (std::size_t n = 0; n < level.Leaves.size(); ++n)
    {
      std::copy_n(values.begin() + level.Leaves[n] * width, width,
        packed.begin() + (level.FirstLeaf + n) * width);
    }
  }
  return packed;
}

} // namespace globalcube

#endif
