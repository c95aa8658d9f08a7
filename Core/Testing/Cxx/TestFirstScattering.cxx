// SPDX-License-Identifier: BSD-3-Clause
// The first scattering gathered as lobes (FirstScattering.h): what a lobe sends is collected or
// escapes, exactly, and it is shared between the directions as its phase function shares it; the
// direct light with lobes stays conservative.
#include "CellModel.h"
#include "CubeTables.h"
#include "DirectLight.h"
#include "FirstScattering.h"
#include "Medium.h"
#include "PhaseTables.h"
#include "SweepOperator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace globalcube;

namespace
{
/**
 * Of the light a point at @p centre (voxel units, grid [0, n]^3) scatters with a
 * Henyey-Greenstein phase function of asymmetry @p g about +x, the shares that reach the plane
 * x = @p front (travelling forward) and the plane x = @p back (backward) inside the grid, by the
 * midpoint rule over the sphere.
 */
std::array<double, 2> SharesOnPlanes(double g, double centre, double front, double back, int n)
{
  const int steps = 600;
  std::array<double, 2> shares{};
  for (int i = 0; i < steps; ++i)
  {
    const double mu = -1.0 + (i + 0.5) * 2.0 / steps;
    const double sine = std::sqrt(1.0 - mu * mu);
    for (int j = 0; j < steps; ++j)
    {
      const double phi = (j + 0.5) * 2.0 * M_PI / steps;
      const double t = ((mu > 0.0 ? front : back) - centre) / mu;
      const double y = centre + t * sine * std::cos(phi);
      const double z = centre + t * sine * std::sin(phi);
      if (y >= 0.0 && y <= n && z >= 0.0 && z <= n)
      {
        shares[mu > 0.0 ? 0 : 1] +=
          PhaseTables::HenyeyGreenstein(g, mu) * (2.0 / steps) * (2.0 * M_PI / steps);
      }
    }
  }
  return shares;
}
} // namespace

TEST(FirstScattering, ALobeSendsItsPowerAsItsPhaseFunctionShares)
{
  // One thin scattering voxel in a void between two black walls four voxels to either side
  // across x; the direct light it scatters travels along +x. The walls collect what the lobe
  // sends forward and backward, as much as a point scattering with the phase function sends onto
  // them (the walls are far enough for the voxel to be seen as a point); the rest escapes.
  const int gap = 4;
  const int n = 2 * gap + 9;
  const int centre = n / 2;
  for (double g : { 0.6, -0.5 })
  {
    Medium medium({ n, n, n }, { 1.0, 1.0, 1.0 }, 1);
    for (int k = 0; k < n; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        for (int x : { centre - gap, centre + gap })
        {
          medium.Extinction[medium.Index(x, j, k)] = INFINITY;
          medium.Albedo[medium.Index(x, j, k)] = 0.0f;
        }
      }
    }
    const std::size_t scatterer = medium.Index(centre, centre, centre);
    medium.Extinction[scatterer] = 0.1f;
    medium.Albedo[scatterer] = 1.0f;
    medium.Anisotropy[scatterer] = static_cast<float>(g);
    const CubeTables tables(8, medium.GetSpacing(), medium.GetExtent());
    PhaseTables phase(tables);
    phase.Prepare(medium.Anisotropy);
    const CellModel cell(tables, &phase);

    std::vector<float> source(medium.GetNumberOfVoxels() * 6, 0.0f);
    std::vector<float> arrival(medium.GetNumberOfVoxels() * 3, 0.0f);
    double sent = 0.0;
    const CellModel::PowerWeights power = cell.GetPowerWeights(medium.Extinction[scatterer]);
    for (int f = 0; f < 6; ++f)
    {
      source[scatterer * 6 + f] = 1.0f;
      sent += power.PerFace[f];
    }
    arrival[3 * scatterer] = 1.0f;
    FirstScattering scattering(medium, tables, cell);
    ASSERT_TRUE(scattering.Compute(source, arrival));
    ASSERT_EQ(scattering.GetNumberOfLobes(), 1u);

    double forward = 0.0;
    double backward = 0.0;
    double escaped = 0.0;
    for (int k = 0; k < n; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        forward += scattering.GetAbsorbedPower()[medium.Index(centre + gap, j, k)];
        backward += scattering.GetAbsorbedPower()[medium.Index(centre - gap, j, k)];
      }
    }
    for (double power : scattering.GetEscapedPower())
    {
      escaped += power;
    }
    const std::array<double, 2> exact =
      SharesOnPlanes(g, centre + 0.5, centre + gap, centre - gap + 1, n);
    std::printf("g %+.1f: of what the lobe sends, forward %.4f (a point's %.4f), backward %.4f "
                "(%.4f), escaped %.4f; its conservative factor %.3f\n",
      g, forward / sent, exact[0], backward / sent, exact[1], escaped / sent,
      scattering.GetLargestCorrection());
    // Conservative: collected plus escaped is what it sends, to round-off.
    EXPECT_NEAR((forward + backward + escaped) / sent, 1.0, 1e-6);
    // Shared between the walls as the phase function shares it.
    EXPECT_NEAR(forward / sent / exact[0], 1.0, 0.1);
    EXPECT_NEAR(backward / sent / exact[1], 1.0, 0.1);
  }
}

TEST(FirstScattering, TheDirectLightStaysConservativeWithLobes)
{
  // Forward-scattering haze with an emitting block and an opaque one: what the emitters emit is
  // absorbed, escapes, or leaves in the relaxation's source (b, or with lobes the rest of b and
  // what the receivers make of the lobes), with and without lobes.
  const int n = 10;
  Medium medium({ n, n, n }, { 1.0, 1.0, 1.0 }, 1);
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), 0.3f);
  std::fill(medium.Albedo.begin(), medium.Albedo.end(), 0.6f);
  std::fill(medium.Anisotropy.begin(), medium.Anisotropy.end(), 0.6f);
  for (int k = 4; k <= 5; ++k)
  {
    for (int j = 4; j <= 5; ++j)
    {
      medium.Emission[medium.Index(1, j, k)] = 1.0f;
      medium.Extinction[medium.Index(1, j, k)] = 2.0f;
      medium.Albedo[medium.Index(1, j, k)] = 0.0f;
      medium.Extinction[medium.Index(6, j, k)] = INFINITY;
      medium.Albedo[medium.Index(6, j, k)] = 0.4f;
    }
  }
  const CubeTables tables(4, medium.GetSpacing(), medium.GetExtent());
  PhaseTables phase(tables);
  phase.Prepare(medium.Anisotropy);
  const CellModel cell(tables, &phase);
  for (bool lobes : { true, false })
  {
    DirectLight::Options options;
    options.ExactFirstScattering = lobes;
    DirectLight light(medium, tables, cell, options);
    ASSERT_TRUE(light.Compute());
    SweepOutputs outputs;
    outputs.Allocate(medium.GetNumberOfVoxels(), 1);
    light.AddTo(outputs, std::vector<double>(medium.GetNumberOfVoxels(), 0.0));
    double emitted = 0.0;
    double absorbed = 0.0;
    double escaped = 0.0;
    double scatteredOn = 0.0;
    for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
    {
      emitted += outputs.Emitted[v];
      absorbed += outputs.Absorbed[v];
      escaped += outputs.Escaped[v];
      const CellModel::PowerWeights power = cell.GetPowerWeights(medium.Extinction[v]);
      for (int f = 0; f < 6; ++f)
      {
        scatteredOn += power.PerFace[f] * light.GetSourceFaces()[v * 6 + f];
      }
    }
    std::printf("lobes %s (%zu): emitted %.6g, absorbed %.6g, escaped %.6g, scattered on %.6g\n",
      lobes ? "on" : "off", light.GetNumberOfLobes(), emitted, absorbed, escaped, scatteredOn);
    EXPECT_EQ(light.GetNumberOfLobes() > 0, lobes);
    EXPECT_NEAR(absorbed + escaped + scatteredOn, emitted, 1e-6 * emitted);
  }
}
