// SPDX-License-Identifier: BSD-3-Clause
// The isotropically scattering half-space (HalfSpace.h): Chandrasekhar's H function against its
// exact moments and published values, its spherical albedo against an independent solution of
// the H equation, and the cell model's escape table against both.
#include "HalfSpace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace globalcube;

namespace
{
/// Moment n of H over mu on [0, 1], by the composite Simpson rule of 2 @p nodes panels.
double Moment(double albedo, int n, int nodes)
{
  double sum = 0.0;
  const int panels = 2 * nodes;
  for (int i = 0; i <= panels; ++i)
  {
    const double mu = static_cast<double>(i) / panels;
    const double weight = (i == 0 || i == panels) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * std::pow(mu, n) * HalfSpace::H(albedo, mu);
  }
  return sum / (3.0 * panels);
}

/**
 * The spherical albedo from Chandrasekhar's nonlinear H equation,
 * 1 / H(mu) = sqrt(1 - a) + (a / 2) Int_0^1 mu' H(mu') / (mu + mu') d mu', solved by iteration on
 * a composite midpoint grid: a method independent of HalfSpace's closed form.
 */
double SphericalAlbedoByIteration(double albedo)
{
  const int n = 1000;
  std::vector<double> mu(n);
  std::vector<double> h(n, 1.0);
  for (int i = 0; i < n; ++i)
  {
    mu[i] = (i + 0.5) / n;
  }
  std::vector<double> next(n);
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    for (int i = 0; i < n; ++i)
    {
      double integral = 0.0;
      for (int j = 0; j < n; ++j)
      {
        integral += mu[j] * h[j] / (mu[i] + mu[j]);
      }
      next[i] = 1.0 / (std::sqrt(1.0 - albedo) + 0.5 * albedo * integral / n);
    }
    h.swap(next);
  }
  double moment = 0.0;
  for (int i = 0; i < n; ++i)
  {
    moment += mu[i] * h[i] / n;
  }
  return 1.0 - 2.0 * std::sqrt(1.0 - albedo) * moment;
}
} // namespace

TEST(HalfSpace, HHasItsExactMomentsAndChandrasekharsValues)
{
  // Int_0^1 H = (2 / a) (1 - sqrt(1 - a)) for every albedo; at a = 1, Int_0^1 H mu = 2 / sqrt(3).
  for (double albedo : { 0.1, 0.5, 0.9, 0.99, 1.0 })
  {
    EXPECT_NEAR(Moment(albedo, 0, 1000), 2.0 / albedo * (1.0 - std::sqrt(1.0 - albedo)), 2e-5)
      << "albedo " << albedo;
  }
  EXPECT_NEAR(Moment(1.0, 1, 1000), 2.0 / std::sqrt(3.0), 2e-5);
  // Chandrasekhar, Radiative Transfer (1950), Table XI (conservative isotropic scattering).
  EXPECT_NEAR(HalfSpace::H(1.0, 0.1), 1.24735, 1e-5);
  EXPECT_NEAR(HalfSpace::H(1.0, 1.0), 2.90781, 1e-5);
  EXPECT_EQ(HalfSpace::H(0.0, 0.7), 1.0);
  EXPECT_EQ(HalfSpace::H(0.6, 0.0), 1.0);
}

TEST(HalfSpace, SphericalAlbedoSolvesTheHEquation)
{
  for (double albedo : { 0.2, 0.6, 0.9 })
  {
    EXPECT_NEAR(HalfSpace::SphericalAlbedo(albedo), SphericalAlbedoByIteration(albedo), 1e-6)
      << "albedo " << albedo;
  }
  EXPECT_NEAR(HalfSpace::SphericalAlbedo(1.0), 1.0, 1e-12);
  EXPECT_NEAR(HalfSpace::SphericalAlbedo(0.0), 0.0, 1e-12);
  // Below the two-stream half-space's (1 - sqrt(1 - a)) / (1 + sqrt(1 - a)) at every albedo.
  for (double albedo : { 0.1, 0.5, 0.9, 0.99 })
  {
    const double s = std::sqrt(1.0 - albedo);
    EXPECT_LT(HalfSpace::SphericalAlbedo(albedo), (1.0 - s) / (1.0 + s)) << "albedo " << albedo;
  }
}

TEST(HalfSpace, EscapeTableReflectsTheSphericalAlbedo)
{
  EXPECT_EQ(HalfSpace::EscapeProbability(1.0), 0.0);
  EXPECT_NEAR(HalfSpace::EscapeProbability(0.0), 2.0 * (1.0 - std::log(2.0)) / 3.0, 1e-7);
  double previous = 0.0;
  for (int i = 1; i < 1000; ++i)
  {
    const double albedo = 1.0 - i / 1000.0;
    const double p = HalfSpace::EscapeProbability(albedo);
    EXPECT_GT(p, previous) << "albedo "
                           << albedo; // a darker half-space lets more out per collision
    previous = p;
    const double reflected = HalfSpace::SphericalAlbedo(albedo);
    EXPECT_NEAR(albedo * p / (1.0 - albedo + albedo * p), reflected, 1e-4 * reflected)
      << "albedo " << albedo;
  }
}

TEST(HalfSpace, RejectsAnAlbedoOrCosineOutsideItsRange)
{
  EXPECT_THROW(HalfSpace::H(1.5, 0.5), std::invalid_argument);
  EXPECT_THROW(HalfSpace::H(0.5, -0.1), std::invalid_argument);
  EXPECT_THROW(HalfSpace::SphericalAlbedo(std::nan("")), std::invalid_argument);
}
