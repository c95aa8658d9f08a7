// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Effects.h
 * The effects analysis (docs/method.md §7d): what a medium calls for -- one channel or three,
 * scattering or a single transport pass, six per-face values where voxels are optically thick,
 * the phase function where an Anisotropy is set, receivers where something scatters -- and the
 * record of what a run simulated and what it skipped. The solvers apply the shortcuts
 * (SolverSettings::EffectShortcuts); each gives the full model's answer where the data allow it.
 */
#ifndef globalcube_Effects_h
#define globalcube_Effects_h

#include "FlatSolver.h"
#include "Medium.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace globalcube
{

/// What the data of one medium need.
struct EffectsAnalysis
{
  int Channels = 1;
  bool Gray = true; ///< one channel, or three identical ones (every property, every voxel)
  std::size_t Voxels = 0;
  std::size_t Scattering = 0;  ///< albedo > 0 and sigma_t > 0 in some channel
  std::size_t Empty = 0;       ///< sigma_t = 0 in every channel
  std::size_t Thick = 0;       ///< optically thick or opaque in some channel (six face values)
  std::size_t Anisotropic = 0; ///< Henyey-Greenstein g != 0 in some channel
  double LargestAlbedo = 0.0;
  std::size_t Emitting = 0; ///< Source > 0 and sigma_t > 0 in some channel
  /// The fewest voxels that emit 90% of the light (by Source times the voxel's emissivity).
  std::size_t PowerCarriers = 0;
};

EffectsAnalysis AnalyseEffects(const Medium& medium);

/// Whether voxel-channel @p n of @p medium is shaded per face (optically thick or opaque).
bool IsThick(const Medium& medium, std::size_t n);
/// The voxels that scatter in some channel, ascending.
std::vector<std::size_t> ScatteringVoxels(const Medium& medium);
/// The voxels with sigma_t > 0 in some channel, ascending.
std::vector<std::size_t> NonEmptyVoxels(const Medium& medium);

/**
 * Whether a flat run relaxes only its @p scattering voxels of @p voxels: the shortcut is on and at
 * least a fifth of the voxels do not scatter (its pass of every voxel at the end then pays for
 * itself within five sweeps), or none scatters (one transport pass).
 */
bool RelaxScatteringOnly(
  const SolverSettings& settings, std::size_t scattering, std::size_t voxels);

/**
 * The share of the voxels that may emit 90% of the light for the emission to count as compact:
 * the direct pass then aims few rays per receiver, and the global cube's fixed directions would
 * miss the small sources (ray effects).
 */
constexpr double CompactEmission = 1.0 / 64.0;

/// Whether a run with @p settings computes the direct light of a medium with @p analysis.
bool UsesDirectLight(const SolverSettings& settings, const EffectsAnalysis& analysis);

/// Channel 0 of @p medium as a gray medium.
Medium FirstChannel(const Medium& medium);
/// @p gray as @p channels identical channels (the scene the GrayChannels shortcut allows).
Medium IdenticalChannels(const Medium& gray, int channels);
/// A gray result as the result of @p channels identical channels.
void ReplicateChannels(SolverResult& result, int channels);

/**
 * Run @p solve on @p medium -- on its first channel where its three channels are identical and
 * the GrayChannels shortcut is on, replicated after -- and record the effects in the result.
 * Returns what @p solve returns (false: aborted, @p result untouched).
 */
bool SolveWithEffects(const Medium& medium, const SolverSettings& settings, SolverResult& result,
  const std::function<bool(const Medium&, SolverResult&)>& solve);

/// One line for the run summary: what @p result simulated for @p analysis, what it skipped, why.
std::string DescribeEffects(
  const EffectsAnalysis& analysis, const SolverSettings& settings, const SolverResult& result);

} // namespace globalcube

#endif
