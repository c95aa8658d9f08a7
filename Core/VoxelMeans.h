// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VoxelMeans.h
 * G averaged over each voxel from G at the voxels' centres (docs/method.md §4d).
 *
 * The global cube gathers G at a voxel's centre; the medium's voxels are boxes of constant
 * properties, and what a voxel absorbs, and what a Monte Carlo walk tallies in it, is G averaged
 * over its volume. The two differ most where G is not linear across the voxel: in and around an
 * emitter, whose centre sees more of its own light than its volume does on average, and in the
 * steep fields near small sources. The cell average of a smooth field f over a box with edges h_a
 * is f(centre) + sum_a h_a^2 / 24 d^2f/dx_a^2 + O(h^4); the second derivative along each axis is
 * the centred difference of the voxel's two neighbours on that axis.
 */
#ifndef globalcube_VoxelMeans_h
#define globalcube_VoxelMeans_h

#include "Medium.h"

#include <cstdint>
#include <vector>

namespace globalcube
{

/**
 * Turn @p incidentRadiation (per voxel and channel, G at the centres) into G averaged over each
 * voxel. A translucent voxel gains (G_- - 2 G + G_+) / 24 along every axis on which both
 * neighbours lie in the grid, are translucent in that channel, are not empty and have a computed
 * G; along any other axis G is not smooth across the voxel's face (a vacuum boundary, a surface)
 * or not known, and the axis adds nothing. Opaque voxels keep their surface's G. Empty voxels
 * (sigma_t = 0 in every channel, where nothing is absorbed) keep G at their centres and give
 * their neighbours nothing, so that G is the same whether or not theirs is computed.
 * @p computed is per voxel (empty: every voxel's G was computed); voxels whose G was not
 * computed stay as they are.
 */
void CentresToVoxelMeans(const Medium& medium, const std::vector<std::uint8_t>& computed,
  std::vector<float>& incidentRadiation);

/**
 * The same where a part of G is known exactly (the direct light's aimed rays): @p meanShift per
 * voxel and channel is that part's exact voxel mean less its centre value, added instead of its
 * curvature; @p secondDifferences per voxel, channel and axis ((voxel * channels + channel) * 3
 * + axis) its second differences, taken out of those of G on every axis used.
 */
void CentresToVoxelMeans(const Medium& medium, const std::vector<std::uint8_t>& computed,
  std::vector<float>& incidentRadiation, const std::vector<float>& meanShift,
  const std::vector<float>& secondDifferences);

} // namespace globalcube

#endif
