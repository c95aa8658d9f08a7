// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TransportBalance.h
 * The gather made conservative (docs/method.md §6).
 *
 * Every receiver gathers along rays from its own centre, so the light the gathers collect from a
 * voxel is not exactly what the cell model lets leave it: the discretised transport is not
 * reciprocal. Next to opaque surfaces the difference reaches per cent, and more may be collected
 * than leaves -- energy created. Walking every gather backwards gives, per voxel face f and
 * channel, the cross-section W_f with which all receivers together collect that face, and the
 * cross-section E_f with which the light leaving through it escapes the grid (through the same
 * rays and face slots). The cell model lets the face send P_f per unit radiance
 * (CellModel::GetPowerWeights). The gathers then see the face as c_f S_f, with
 *
 *     c_f = P_f / (W_f + E_f)                      for each face of an opaque voxel,
 *     c_f = sum_g P_g / sum_g (W_g + E_g)          for every face of any other voxel.
 *
 * The faces of an opaque voxel are separate surfaces; the faces of a translucent voxel share its
 * volume, and a per-face factor would redistribute light between them even where the voxel as a
 * whole is balanced (in a homogeneous medium, where c = 1 keeps a uniform field uniform). With it
 * the collected plus the escaped power equals the power that leaves, for every opaque face and
 * for every translucent voxel whose faces are equal; what remains of the global balance is the
 * translucent voxels' per-face mismatch times the spread of their faces. c - 1 is the transport's
 * local reciprocity error, reported in the run summary.
 */
#ifndef globalcube_TransportBalance_h
#define globalcube_TransportBalance_h

#include <cstddef>
#include <vector>

namespace globalcube
{
class CellModel;
class CubeTables;
class Medium;

struct TransportBalance
{
  int Channels = 1;
  /// Per face value ((voxel * FaceCount + face) * channels + channel): the gathers see
  /// Correction S_f + Coupling sum_g MeanWeight_g S_g of the voxel's faces S (Show).
  std::vector<float> Correction;
  std::vector<float> Coupling;
  std::vector<float> MeanWeight;
  /// E_f per face value: the power that escapes the grid per unit radiance the gathers see.
  std::vector<float> Escape;
  /// The smallest and largest per-face correction over the faces that send light (1, 1 without
  /// any).
  double SmallestCorrection = 1.0;
  double LargestCorrection = 1.0;

  /// The faces as the gathers see them.
  void Show(const std::vector<float>& faces, std::vector<float>& shown) const;
  /**
   * The power escaping from each voxel and channel (index voxel * channels + channel) with face
   * values @p faces.
   */
  void EscapedPower(const std::vector<float>& faces, std::vector<double>& escaped) const;
};

/**
 * W_f (@p collection) and E_f (@p escape) per face value: every receiver's gather walked
 * backwards (CPU, threaded) for @p medium with the tables and cell model of a sweep. Both
 * backends gather the same rays and face slots (FaceSlots.h).
 */
void GatherBackwards(const Medium& medium, const CubeTables& tables, const CellModel& cell,
  std::vector<double>& collection, std::vector<double>& escape);

/// The correction of the sweeps on @p medium with @p tables and @p cell (GatherBackwards).
TransportBalance BalanceTransport(
  const Medium& medium, const CubeTables& tables, const CellModel& cell);

/// Bytes BalanceTransport and its result take for @p values face values on @p threads threads.
std::size_t EstimateTransportBalanceMemory(std::size_t faceValues, std::size_t threads);

} // namespace globalcube

#endif
