// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RefinementOracles.h
 * Which leaves of an ElementTree split (paper §4, docs/method.md §7c). The static oracle looks at
 * the medium (the Haar detail coefficients of MediumHierarchy), the dynamic oracle at the light
 * (the spread of a leaf's face values relative to the scene's radiosity range). RefineLeaves runs
 * one refinement pass with both.
 */
#ifndef globalcube_RefinementOracles_h
#define globalcube_RefinementOracles_h

#include <array>
#include <cstddef>
#include <cstdint>

namespace globalcube
{
class ElementTree;
class MediumHierarchy;

/**
 * The static oracle: a cell of level m >= 1 is to split when a detail coefficient inside its
 * support, at any level <= m, exceeds the threshold: of the opacity (in [0, 1]) above
 * @p opacityThreshold, or of the emission (relative to the largest) above @p emissionThreshold.
 */
class StaticOracle
{
public:
  /// Its bit in HierarchyLevel::RefinedBy.
  static constexpr std::uint8_t Flag = 1;

  /// The oracle over @p media, which must outlive it.
  StaticOracle(const MediumHierarchy& media, double emissionThreshold, double opacityThreshold);

  bool Selects(int level, std::size_t cell) const;

private:
  const MediumHierarchy& Media;
  const double EmissionThreshold;
  const double OpacityThreshold;
};

/**
 * The largest minus the smallest face value of the leaves that emit nothing, per channel: the
 * range of the light the scene scatters, as a picture shows it with its lamps saturated. (A lamp
 * is often orders of magnitude brighter than anything it lights; relative to its radiance no
 * lit surface would ever be refined.) That of all leaves where every leaf emits.
 */
std::array<double, 3> RadiosityRange(const ElementTree& tree);

/**
 * The dynamic oracle: a leaf is to split when its face values differ by more than
 * @p radiosityThreshold times the radiosity range, among themselves or from the face of the
 * neighbour each one touches. The paper compares a cluster's own faces, which in thin haze are
 * always equal (its light is isotropic); the jump to the neighbours is what shows there that one
 * element cannot represent the light across it (beside a lamp, at the edge of a shadow).
 */
class DynamicOracle
{
public:
  /// Its bit in HierarchyLevel::RefinedBy.
  static constexpr std::uint8_t Flag = 2;

  /// The oracle on the faces of @p tree, which must outlive it, with their range as it is now.
  DynamicOracle(const ElementTree& tree, double radiosityThreshold);

  const std::array<double, 3>& GetRange() const { return this->Range; }
  bool Selects(int level, std::size_t cell) const;

private:
  const ElementTree& Tree;
  const double RadiosityThreshold;
  const std::array<double, 3> Range;
};

/**
 * One refinement pass: splits every leaf above level @p stage that an oracle selects and returns
 * the number of leaves split. The dynamic oracle judges the leaves as the pass finds them, so a
 * leaf splits by one level per pass; the static oracle judges the children this creates too, so
 * it cascades down to @p stage in one pass.
 */
std::size_t RefineLeaves(
  ElementTree& tree, int stage, const StaticOracle& staticOracle, double radiosityThreshold);

} // namespace globalcube

#endif
