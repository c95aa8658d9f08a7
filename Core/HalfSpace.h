// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HalfSpace.h
 * The reflection of a semi-infinite medium that scatters isotropically with albedo a: what an
 * opaque voxel of the voxel medium is at its surface (docs/method.md §4). Chandrasekhar's H
 * function of isotropic scattering gives it exactly; the cell model takes its escape probability
 * per collision at an opaque surface from it, so that an opaque voxel reflects diffuse light as
 * the half-space does, and emits as much as Kirchhoff's law then allows.
 */
#ifndef globalcube_HalfSpace_h
#define globalcube_HalfSpace_h

#include <array>

namespace globalcube
{
namespace HalfSpace
{
/**
 * Chandrasekhar's H(mu) for isotropic scattering with single-scattering albedo @p albedo in
 * [0, 1], mu in [0, 1], by its closed form (Chandrasekhar, Radiative Transfer, 1950, ch. V):
 * ln H(mu) = -(mu / pi) Int_0^{pi/2} ln(1 - a theta cot theta) / (cos^2 theta + mu^2 sin^2 theta)
 * d theta, taken by Gauss-Legendre quadrature in sqrt(theta), which resolves the logarithmic
 * singularity at theta = 0 of the conservative case.
 */
double H(double albedo, double mu);

/**
 * The spherical albedo: of light arriving diffusely (isotropic radiance over the half-space's
 * hemisphere), the share the half-space reflects, 1 - 2 sqrt(1 - a) Int_0^1 H(mu) mu d mu.
 */
double SphericalAlbedo(double albedo);

/// Nodes of the table of the escape probability per collision (CellModel.h).
constexpr int EscapeTableNodes = 65;

/**
 * The escape probability per collision P_s(a) for which a voxel whose collided light escapes with
 * P_s per flight reflects the spherical albedo A: R = a P_s / (1 - a + a P_s) = A, so
 * P_s = A (1 - a) / (a (1 - A)). Tabulated as P_s / s over s = sqrt(1 - a) at EscapeTableNodes
 * equal steps from s = 0 (a = 1, where P_s / s tends to sqrt(3) / 4) to s = 1 (a = 0, where it
 * tends to 2 (1 - ln 2) / 3), a smooth function there. Node i is s = i / (EscapeTableNodes - 1).
 */
const std::array<float, EscapeTableNodes>& EscapeTable();

/// P_s(@p albedo): the table interpolated linearly in s, times s (the same rule as the shaders').
double EscapeProbability(double albedo);
} // namespace HalfSpace
} // namespace globalcube

#endif
