// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AccuracyPresets.h
 * The accuracy presets: settings that trade accuracy for time, chosen from the Pareto front of
 * `globalcube-bench accuracy` (docs/accuracy.md gives each preset's measured error and cost): the
 * frame-buffer size sets the error, the tolerance matters little at moderate albedo. Draft and
 * Balanced lie on the front; Precise and Reference keep a tight tolerance, which costs sweeps at
 * moderate albedo and is what high albedo needs (the relaxation's error is about the tolerance
 * over 1 - albedo).
 * A preset fixes the frame-buffer size, the convergence tolerance, the hierarchy, the final
 * gathers and the multi-level gather; Custom leaves the settings as they were set by hand.
 */
#ifndef globalcube_AccuracyPresets_h
#define globalcube_AccuracyPresets_h

#include "FlatSolver.h"
#include "Settings.h"

namespace globalcube
{

/// @p settings with the choices of @p accuracy for @p medium (Custom: unchanged).
SolverSettings ApplyAccuracy(Accuracy accuracy, const Medium& medium, SolverSettings settings);

} // namespace globalcube

#endif
