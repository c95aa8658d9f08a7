// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MonteCarlo.h
 * An independent reference solver of the same radiative transfer equation: analog random walks
 * (emission sampled by power, exponential free paths, analog absorption, Henyey-Greenstein
 * scattering, vacuum boundary) with a track-length estimator of the incident radiation G per
 * voxel. It shares no code with the global cube: it is the check the global cube is measured
 * against.
 */
#ifndef globalcube_MonteCarlo_h
#define globalcube_MonteCarlo_h

#include "Medium.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace globalcube
{
class Distribution;

struct MonteCarloSettings
{
  long long Histories = 1000000; ///< photon bundles per channel, over all batches
  std::uint64_t Seed = 1;
  int Batches = 16; ///< independent batches: their spread gives the standard error
  /// Exactly opaque voxels (sigma_t = infinity) are walked with this optical thickness per voxel.
  double OpaqueOpticalThickness = 1e4;
  int NumberOfThreads = 0;
  /// The processes the batches are divided among (each runs every N-th, the tallies are summed
  /// over all; the answer is the same on every process and for any number of them, to
  /// round-off); null: this one alone.
  const Distribution* Processes = nullptr;
};

struct MonteCarloResult
{
  int Channels = 1;
  /// Per voxel and channel: the batch mean of G and its standard error.
  std::vector<double> IncidentRadiation;
  std::vector<double> StandardError;
  std::vector<double> EmittedPower;
  std::vector<double> AbsorbedPower;
  std::vector<double> EscapedPower;
  double Seconds = 0.0;
};

class MonteCarlo
{
public:
  /// Called after each batch with the fraction done; return false to abort.
  using ProgressCallback = std::function<bool(double)>;

  MonteCarlo(const Medium& medium, const MonteCarloSettings& settings);
  /// Returns false (result untouched) when aborted.
  bool Solve(MonteCarloResult& result, const ProgressCallback& progress = ProgressCallback()) const;

private:
  const Medium& TheMedium;
  MonteCarloSettings Settings;
};

/**
 * How far an estimate of G is from a walk of the same medium, over the entries (voxels and
 * channels) of the voxels that are not opaque, relative to the walk's RMS there. Opaque voxels
 * are left out: the walk's G inside them is the light of their skin, the global cube's the light
 * at their surface.
 */
struct WalkDistance
{
  double Raw = 0.0;       ///< the RMS difference
  double WalkError = 0.0; ///< the walk's own statistical error: the RMS of its standard errors
  /// Raw with the walk's error taken out in quadrature (0 where Raw is below it): the error of
  /// the estimate itself, as far as the walk can tell.
  double GetEstimateError() const;
};

/// The distance of @p estimate (G per voxel and channel) from @p walk, a walk of @p medium.
WalkDistance MeasureAgainstWalk(
  const Medium& medium, const MonteCarloResult& walk, const std::vector<float>& estimate);
WalkDistance MeasureAgainstWalk(
  const Medium& medium, const MonteCarloResult& walk, const std::vector<double>& estimate);

} // namespace globalcube

#endif
