// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DirectLightSweep.h
 * A sweep operator of the scattered light X = b + K X (DirectLight.h) over any backend's operator
 * of K, which runs on the medium without its Source: every sweep adds the first-collision source b
 * to the faces it computes, and the outputs add what the direct light and the emitters' own light
 * contribute. The faces it loads, computes and stores are X alone; the faces it does not carry
 * (the emitters' own, and the b of the first scattering's lobes) are added to the solver's result
 * at the end (DirectLight::GetUnrelaxedFaces).
 */
#ifndef globalcube_DirectLightSweep_h
#define globalcube_DirectLightSweep_h

#include "SweepOperator.h"

#include <memory>

namespace globalcube
{
class DirectLight;

/// @p scattered: the operator on the medium without Source; @p balance: its transport balance.
std::unique_ptr<SweepOperator> MakeDirectLightSweep(std::unique_ptr<SweepOperator> scattered,
  const DirectLight& light, const TransportBalance& balance);

} // namespace globalcube

#endif
