// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TransportBalance.h
 * The gather made conservative (docs/method.md §6).
 *
 * Every receiver gathers along rays from its own centre, so the light the gathers collect from a
 * voxel is not exactly what the cell model lets leave it: the discretised transport is not
 * reciprocal. The difference is largest next to opaque surfaces, and more may be collected than
 * leaves -- energy created. Walking every gather backwards gives, per voxel face f and
 * channel, the cross-section W_f with which all receivers together collect that face, and the
 * cross-section E_f with which its light escapes the grid (through the same rays and face
 * slots). The cell model lets the face send P_f per unit radiance (CellModel::GetPowerWeights).
 * With the face's own factor c_f = P_f / (W_f + E_f), the voxel's c = sum P / sum (W + E), and the
 * voxel's power-weighted mean face Sbar = sum_g P_g S_g / sum_g P_g, the gathers see
 *
 *     shown_f = c_f S_f + lambda (c - c_f) Sbar.
 *
 * For any lambda, sum_f (W_f + E_f) shown_f = sum_f P_f S_f: what is collected plus what escapes
 * is what leaves, so emitted = absorbed + escaped holds to round-off at the fixed point and the
 * transport can never create energy. lambda = 1 corrects the mean face as a whole and only the
 * faces' departures from it face by face, so a uniform field stays uniform (in a homogeneous
 * medium c = 1 while the c_f differ); lambda is lowered where that could make a face the cell
 * model produces negative (opaque voxels, P_u = 0: lambda = 0, each face a surface of its own;
 * anisotropic voxels: 0). c - 1 and c_f - 1 are the transport's local reciprocity error, reported
 * in the run summary.
 */
#ifndef globalcube_TransportBalance_h
#define globalcube_TransportBalance_h

#include <cstddef>
#include <functional>
#include <vector>

namespace globalcube
{
class CellModel;
class CubeTables;
class Distribution;
class GatherPyramid;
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
  /// The smallest and largest c of the translucent voxels and c_f of the opaque faces that send
  /// light (1, 1 without any).
  double SmallestCorrection = 1.0;
  double LargestCorrection = 1.0;
  /// Per voxel, the work of its gather: the rays it walks and their voxel steps (a voxel the
  /// backward pass skips, the mean of the others). A divided sweep shares its receivers by it.
  std::vector<float> GatherWork;

  /// The faces as the gathers see them.
  void Show(const std::vector<float>& faces, std::vector<float>& shown) const;
  /**
   * The power escaping from each voxel and channel (index voxel * channels + channel) with face
   * values @p faces.
   */
  void EscapedPower(const std::vector<float>& faces, std::vector<double>& escaped) const;
};

/// Gets the fraction of the backward pass done, between batches of receivers; returns false to
/// abort it.
using BalanceProgress = std::function<bool(double)>;

/**
 * W_f (@p collection) and E_f (@p escape) per face value: every receiver's gather walked
 * backwards (CPU, threaded) for @p medium with the tables and cell model of a sweep. Both
 * backends gather the same rays and face slots (FaceSlots.h). Returns false when @p progress
 * aborted the pass (the outputs are then incomplete). With @p processes, each process walks its
 * share of the receivers (OwnShare) and every process gets the sums of all, the same as one
 * process's to the bit (fixed-point sums); @p progress must then not abort. @p work, where
 * given, gets TransportBalance::GatherWork. With @p pyramid, the gather is multi-level
 * (MultiLevelRay.h).
 */
bool GatherBackwards(const Medium& medium, const CubeTables& tables, const CellModel& cell,
  std::vector<double>& collection, std::vector<double>& escape,
  const BalanceProgress& progress = BalanceProgress(), const Distribution* processes = nullptr,
  std::vector<float>* work = nullptr, const GatherPyramid* pyramid = nullptr);

/// The correction of the sweeps on @p medium with @p tables and @p cell, multi-level with
/// @p pyramid (GatherBackwards).
TransportBalance BalanceTransport(const Medium& medium, const CubeTables& tables,
  const CellModel& cell, const GatherPyramid* pyramid = nullptr);
/// The same into @p balance, reporting the backward pass to @p progress; false when it aborted
/// (@p balance is then unspecified). The backward pass divided among @p processes as in
/// GatherBackwards.
bool BalanceTransport(const Medium& medium, const CubeTables& tables, const CellModel& cell,
  const BalanceProgress& progress, TransportBalance& balance,
  const Distribution* processes = nullptr, const GatherPyramid* pyramid = nullptr);

/// Bytes BalanceTransport and its result take for @p values face values on @p threads threads.
std::size_t EstimateTransportBalanceMemory(std::size_t faceValues, std::size_t threads);

} // namespace globalcube

#endif
