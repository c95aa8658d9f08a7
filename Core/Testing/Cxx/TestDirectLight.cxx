// SPDX-License-Identifier: BSD-3-Clause
// The direct pass alone (DirectLight.h): conservation per emitter, the error of the cluster cut,
// the growth of its rays with the emitters.
#include "CellModel.h"
#include "CubeTables.h"
#include "DirectLight.h"
#include "Medium.h"
#include "SweepOperator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace globalcube;

namespace
{
/// A weakly absorbing, non-scattering medium of @p n^3 unit voxels.
Medium Haze(int n, float extinction)
{
  Medium medium({ n, n, n }, { 1.0, 1.0, 1.0 }, 1);
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), extinction);
  return medium;
}

/// Emission @p source in the box [lower, upper] of voxel indices, opaque where @p opaque.
void Emit(Medium& medium, const std::array<int, 3>& lower, const std::array<int, 3>& upper,
  float source, bool opaque)
{
  for (int k = lower[2]; k <= upper[2]; ++k)
  {
    for (int j = lower[1]; j <= upper[1]; ++j)
    {
      for (int i = lower[0]; i <= upper[0]; ++i)
      {
        medium.Emission[medium.Index(i, j, k)] = source;
        if (opaque)
        {
          medium.Extinction[medium.Index(i, j, k)] = INFINITY;
        }
      }
    }
  }
}

/// The direct pass of @p medium at R = @p resolution: its outputs added to zero sweep outputs.
struct DirectRun
{
  DirectRun(const Medium& medium, int resolution,
    const DirectLight::Options& options = DirectLight::Options())
    : Tables(resolution, medium.GetSpacing(), medium.GetExtent())
    , Cell(Tables)
    , Light(medium, Tables, Cell, options)
  {
    EXPECT_TRUE(this->Light.Compute());
    this->Outputs.Allocate(medium.GetNumberOfVoxels(), medium.GetNumberOfChannels());
    this->Light.AddTo(
      this->Outputs, std::vector<double>(medium.GetNumberOfVoxels() * medium.GetNumberOfChannels()));
  }
  CubeTables Tables;
  CellModel Cell;
  DirectLight Light;
  SweepOutputs Outputs;
};

double Sum(const std::vector<double>& values)
{
  double sum = 0.0;
  for (double value : values)
  {
    sum += value;
  }
  return sum;
}

/// Voxels three or more voxels (per axis) from every emitter of @p medium.
std::vector<std::size_t> FarFromEmitters(const Medium& medium)
{
  const std::array<int, 3>& n = medium.GetExtent();
  std::vector<std::size_t> far;
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        bool isFar = true;
        for (int c = std::max(0, k - 2); isFar && c <= std::min(n[2] - 1, k + 2); ++c)
        {
          for (int b = std::max(0, j - 2); isFar && b <= std::min(n[1] - 1, j + 2); ++b)
          {
            for (int a = std::max(0, i - 2); isFar && a <= std::min(n[0] - 1, i + 2); ++a)
            {
              isFar = medium.Emission[medium.Index(a, b, c)] == 0.0f;
            }
          }
        }
        if (isFar)
        {
          far.push_back(medium.Index(i, j, k));
        }
      }
    }
  }
  return far;
}
} // namespace

TEST(DirectLight, NothingEmittedNothingArrives)
{
  const DirectRun run(Haze(8, 0.3f), 4);
  EXPECT_EQ(run.Light.GetNumberOfEmitters(), 0u);
  EXPECT_EQ(Sum(run.Outputs.Emitted), 0.0);
  for (float g : run.Outputs.IncidentRadiation)
  {
    ASSERT_EQ(g, 0.0f);
  }
}

TEST(DirectLight, WhatIsDeliveredAndEscapesIsWhatIsEmitted)
{
  // A translucent voxel, a translucent block and an opaque slab (whose covered faces light their
  // neighbours only) in an absorbing medium: per emitter, the power every receiver collides plus
  // what escapes is what it emits; the factors that make it so stay within 5% of 1.
  Medium medium = Haze(14, 0.3f);
  Emit(medium, { 2, 2, 2 }, { 2, 2, 2 }, 1.0f, false);
  Emit(medium, { 9, 2, 3 }, { 10, 3, 4 }, 0.5f, false);
  Emit(medium, { 4, 9, 9 }, { 7, 11, 9 }, 2.0f, true);
  const DirectRun run(medium, 4);
  EXPECT_EQ(run.Light.GetNumberOfEmitters(), 1u + 8u + 12u);
  const double emitted = Sum(run.Outputs.Emitted);
  const double absorbed = Sum(run.Outputs.Absorbed);
  const double escaped = Sum(run.Outputs.Escaped);
  std::printf("emitted %.6g, absorbed %.6g, escaped %.6g, correction %.4f .. %.4f\n", emitted,
    absorbed, escaped, run.Light.GetSmallestCorrection(), run.Light.GetLargestCorrection());
  EXPECT_GT(escaped, 0.0);
  EXPECT_NEAR(absorbed + escaped, emitted, 1e-7 * emitted);
  EXPECT_GT(run.Light.GetSmallestCorrection(), 0.95);
  EXPECT_LT(run.Light.GetLargestCorrection(), 1.05);
}

TEST(DirectLight, TheClusterCutStaysWithinAPercentOfEveryEmitterAlone)
{
  // Scattered translucent emitters and an opaque slab: clusters in place of their emitters change
  // G by less than a percent (RMS) where every emitter is three voxels or more away, for fewer
  // rays.
  Medium medium = Haze(24, 0.1f);
  for (int e = 0; e < 60; ++e)
  {
    const int i = 2 + (e * 7) % 8, j = 2 + (e * 5) % 9, k = 14 + (e * 3) % 7;
    Emit(medium, { i, j, k }, { i, j, k }, 1.0f + 0.1f * (e % 5), false);
  }
  Emit(medium, { 14, 14, 2 }, { 19, 19, 3 }, 3.0f, true);
  DirectLight::Options everyEmitter;
  everyEmitter.OpeningAngle = 0.0;
  everyEmitter.ClusterError = 0.0;
  const DirectRun exact(medium, 4, everyEmitter);
  const DirectRun clustered(medium, 4);
  double squares = 0.0;
  double reference = 0.0;
  double worst = 0.0;
  for (std::size_t v : FarFromEmitters(medium))
  {
    const double g = clustered.Outputs.IncidentRadiation[v];
    const double e = exact.Outputs.IncidentRadiation[v];
    squares += (g - e) * (g - e);
    reference += e * e;
    worst = std::max(worst, std::fabs(g - e) / e);
  }
  const double rms = std::sqrt(squares / reference);
  std::printf("cluster cut: %.1f rays per receiver (every emitter: %.1f), RMS %.4f, worst %.4f\n",
    clustered.Light.GetRaysPerReceiver(), exact.Light.GetRaysPerReceiver(), rms, worst);
  EXPECT_LT(rms, 0.01);
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(clustered.Light.GetRaysPerReceiver(), 0.7 * exact.Light.GetRaysPerReceiver());
}

TEST(DirectLight, RaysPerReceiverGrowWithTheLogOfTheEmitters)
{
  // The same optically thin emitting block (an eighth of the box's edge) on grids of 16^3, 32^3
  // and 48^3 voxels: 8, 64 and 216 emitters. The rays per receiver grow slower than the block's
  // surface in voxels (emitters^(2/3)): far receivers take a level of the tree per refinement;
  // the receivers next to the block, whose share falls as the grid refines, resolve its surface.
  std::vector<double> rays;
  std::vector<double> emitters;
  for (int n : { 16, 32, 48 })
  {
    Medium medium = Haze(n, 0.002f);
    const int lower = 7 * n / 16;
    const int edge = n / 8;
    Emit(medium, { lower, lower, lower }, { lower + edge - 1, lower + edge - 1, lower + edge - 1 },
      1.0f, false);
    rays.push_back(DirectRun(medium, 2).Light.GetRaysPerReceiver());
    emitters.push_back(edge * edge * edge);
    std::printf("%d^3 voxels, %g emitters: %.2f rays per receiver\n", n, emitters.back(),
      rays.back());
  }
  for (std::size_t n = 1; n < rays.size(); ++n)
  {
    EXPECT_LT(rays[n] / rays[n - 1], std::pow(emitters[n] / emitters[n - 1], 2.0 / 3.0));
  }
}

namespace
{
/**
 * G at @p x from a unit cube of extinction @p sigma and emission e = 1 centred at the origin, in
 * vacuum: the volume integral of sigma exp(-sigma s(y)) / |x - y|^2, s(y) the path from y out of
 * the cube towards x, by the midpoint rule on @p n^3 points.
 */
double CubeEmitterIncident(const std::array<double, 3>& x, double sigma, int n)
{
  double sum = 0.0;
  const double cell = 1.0 / n;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const std::array<double, 3> y = { -0.5 + (i + 0.5) * cell, -0.5 + (j + 0.5) * cell,
          -0.5 + (k + 0.5) * cell };
        std::array<double, 3> d{};
        double r2 = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          d[a] = x[a] - y[a];
          r2 += d[a] * d[a];
        }
        const double r = std::sqrt(r2);
        double inside = INFINITY;
        for (int a = 0; a < 3; ++a)
        {
          if (d[a] != 0.0)
          {
            inside = std::min(inside, ((d[a] > 0.0 ? 0.5 : -0.5) - y[a]) / (d[a] / r));
          }
        }
        sum += sigma * std::exp(-sigma * inside) / r2;
      }
    }
  }
  return sum * cell * cell * cell;
}
} // namespace

TEST(DirectLight, TheNearFieldDoesNotDependOnTheCubesResolution)
{
  // One translucent emitting voxel in a void: G at the centres of the receivers within NearField,
  // which the receivers' own pixels gather, against the exact integral over the emitter. Split
  // into sub-rays (NearFieldResolution) a small cube's pixels see it as well as a large cube's;
  // a pixel's single ray sees the emitter or misses it (ray effects).
  Medium medium = Haze(7, 0.0f);
  Emit(medium, { 3, 3, 3 }, { 3, 3, 3 }, 1.0f, false);
  medium.Extinction[medium.Index(3, 3, 3)] = 1.0f;
  const std::vector<std::array<int, 3>> offsets = { { 1, 0, 0 }, { 1, 1, 0 }, { 1, 1, 1 },
    { 2, 0, 0 }, { 2, 1, 0 }, { 2, 1, 1 }, { 2, 2, 1 }, { 2, 2, 2 } };
  const auto worstError = [&](int resolution, const DirectLight::Options& options)
  {
    const DirectRun run(medium, resolution, options);
    double worst = 0.0;
    for (const std::array<int, 3>& o : offsets)
    {
      const double exact =
        CubeEmitterIncident({ double(o[0]), double(o[1]), double(o[2]) }, 1.0, 64);
      const double g = run.Outputs.IncidentRadiation[medium.Index(3 + o[0], 3 + o[1], 3 + o[2])];
      worst = std::max(worst, std::fabs(g / exact - 1.0));
    }
    return worst;
  };
  DirectLight::Options pixelRays;
  pixelRays.NearFieldResolution = 0;
  for (int resolution : { 4, 8 })
  {
    const double split = worstError(resolution, DirectLight::Options());
    const double single = worstError(resolution, pixelRays);
    std::printf("R = %d: worst error of G %.4f with sub-rays, %.4f with the pixels' rays\n",
      resolution, split, single);
    EXPECT_LT(split, 0.02);
    EXPECT_GT(single, 0.05);
  }
}
