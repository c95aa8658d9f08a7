// SPDX-License-Identifier: BSD-3-Clause
// Randomized hard cases: a fixed-seed generator of small random volumes and settings -- any extents
// from 1 to 6, anisotropic spacing from 1e-3 to 1e3, gray or RGB, empty, hazy, thick and opaque
// voxels side by side, albedo up to 0.95, sparse sources over 24 decades, Henyey-Greenstein g --
// and on every case the invariants a user relies on: finite non-negative outputs, no energy
// created, a residual that does not grow, the same answer twice and for one or two threads.
// GLOBALCUBE_RANDOM_CASES sets the number of cases (default 300), and GLOBALCUBE_RANDOM_FIRST_CASE
// the first one solved (default 0: a failing case i reruns alone with first case i and i + 1
// cases); GLOBALCUBE_TEST_BACKEND=opengl runs them on the OpenGL backend.
#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

using namespace globalcube;

namespace
{
struct RandomCase
{
  Medium TheMedium;
  SolverSettings Settings;
  std::string Description;
  bool Thin =
    true; ///< no voxel optically thick (ThickOpticalSize along its shortest edge) or opaque
};

RandomCase MakeCase(std::mt19937& random)
{
  std::uniform_int_distribution<int> size(1, 6);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::array<int, 3> extent = { size(random), size(random), size(random) };
  const double scale = std::pow(10.0, -3.0 + 6.0 * unit(random));
  const std::array<double, 3> spacing = { scale * (0.5 + unit(random)),
    scale * (0.5 + unit(random)), scale * (0.5 + unit(random)) };
  const int channels = unit(random) < 0.3 ? 3 : 1;
  RandomCase c{ Medium(extent, spacing, channels), SolverSettings(), "" };
  Medium& medium = c.TheMedium;
  const double h = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  const bool anisotropic = unit(random) < 0.3;
  const float g = static_cast<float>(-0.8 + 1.6 * unit(random));
  bool emitting = false;
  // A third of the cases only empty and thin voxels (where the gather is nearly reciprocal), the
  // rest all kinds side by side.
  const bool thinOnly = unit(random) < 1.0 / 3.0;
  for (std::size_t n = 0; n < medium.GetNumberOfVoxels(); ++n)
  {
    // The kind of voxel: empty, haze, thick, opaque.
    const double kind = thinOnly ? 0.6 * unit(random) : unit(random);
    const double tau = kind < 0.25 ? 0.0 : (kind < 0.6 ? 0.04 * unit(random) : 5.0 * unit(random));
    const bool opaque = kind > 0.9;
    const double shortest = std::min({ spacing[0], spacing[1], spacing[2] });
    c.Thin = c.Thin && !opaque && tau / h * shortest < ThickOpticalSize;
    const double source = unit(random) < 0.15 ? std::pow(10.0, -12.0 + 24.0 * unit(random)) : 0.0;
    emitting = emitting || source > 0.0;
    for (int ch = 0; ch < channels; ++ch)
    {
      const std::size_t m = n * channels + ch;
      medium.Extinction[m] = opaque ? INFINITY : static_cast<float>(tau / h);
      medium.Albedo[m] = static_cast<float>(0.95 * unit(random));
      medium.Emission[m] = static_cast<float>(source * (ch + 1));
      medium.Anisotropy[m] = anisotropic ? g : 0.0f;
    }
  }
  if (!emitting)
  {
    medium.Emission[0] = 1.0f; // every case has a source (which may sit in an empty voxel)
  }
  c.Settings.FrameBufferSize = 2 + static_cast<int>(3.0 * unit(random));
  c.Settings.ConvergenceTolerance = 1e-6;
  c.Settings.MaximumIterations = 400;
  c.Settings.Acceleration = SolverSettings::AccelerationType::Jacobi;
  std::ostringstream description;
  description << extent[0] << "x" << extent[1] << "x" << extent[2] << " h " << spacing[0] << ","
              << spacing[1] << "," << spacing[2] << " channels " << channels << " R "
              << c.Settings.FrameBufferSize << (anisotropic ? " g " : "")
              << (anisotropic ? std::to_string(g) : "");
  c.Description = description.str();
  return c;
}

int NumberOfCases()
{
  const char* text = std::getenv("GLOBALCUBE_RANDOM_CASES");
  return text ? std::max(1, std::atoi(text)) : 300;
}

int FirstCase()
{
  const char* text = std::getenv("GLOBALCUBE_RANDOM_FIRST_CASE");
  return text ? std::max(0, std::atoi(text)) : 0;
}
} // namespace

TEST(RandomizedCases, InvariantsHoldOnEveryCase)
{
  std::mt19937 random(20261212);
  const int cases = NumberOfCases();
  const int first = FirstCase();
  double worstImbalance = 0.0;
  double worstThinImbalance = 0.0;
  int thinCases = 0;
  for (int i = 0; i < cases; ++i)
  {
    const RandomCase c = MakeCase(random); // every case, so that case i is the same from any first
    if (i < first)
    {
      continue;
    }
    SCOPED_TRACE("case " + std::to_string(i) + ": " + c.Description);
    ASSERT_EQ(c.TheMedium.Validate(), "");
    thinCases += c.Thin ? 1 : 0;
    SolverResult first;
    ASSERT_TRUE(FlatSolver(c.TheMedium, c.Settings)
                  .Solve(first, FlatSolver::ProgressCallback(), test::TestBackend()));
    // Finite, non-negative outputs.
    for (const std::vector<float>* values :
      { &first.Faces, &first.Radiosity, &first.IncidentRadiation })
    {
      for (float v : *values)
      {
        ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << v;
      }
    }
    // No energy created or lost.
    for (int ch = 0; ch < first.Channels; ++ch)
    {
      const double emitted = first.EmittedPower[ch];
      const double accounted = first.AbsorbedPower[ch] + first.EscapedPower[ch];
      ASSERT_TRUE(std::isfinite(accounted));
      if (emitted == 0.0)
      {
        EXPECT_EQ(accounted, 0.0) << "channel " << ch << ": light without a source";
        continue;
      }
      const double imbalance = std::fabs(accounted - emitted) / emitted;
      EXPECT_LT(imbalance, 1e-3) << "channel " << ch;
      double& worst = c.Thin ? worstThinImbalance : worstImbalance;
      worst = std::max(worst, imbalance);
    }
    // The residual does not grow over two sweeps (after the first sweeps, down to the
    // single-precision floor). An order-preserving sweep could not raise the largest relative
    // update even in one, but the transport balance shows each face with a share of its voxel's
    // mean, lambda (c - c_f) Sbar, negative where c_f > c (TransportBalance.h): where light
    // passes back and forth between two faces, one sweep may raise it a little.
    for (std::size_t s = 3; s < first.Steps.size(); ++s)
    {
      EXPECT_LE(first.Steps[s].MaxUpdate, first.Steps[s - 2].MaxUpdate * 1.001 + 1e-6)
        << "step " << s;
    }
    // The same run twice gives the same answer; one thread the same as two (CPU).
    SolverSettings oneThread = c.Settings;
    oneThread.NumberOfThreads = 1;
    SolverResult second;
    ASSERT_TRUE(FlatSolver(c.TheMedium, oneThread)
                  .Solve(second, FlatSolver::ProgressCallback(), test::TestBackend()));
    ASSERT_EQ(second.Faces.size(), first.Faces.size());
    for (std::size_t n = 0; n < first.Faces.size(); ++n)
    {
      ASSERT_NEAR(second.Faces[n], first.Faces[n], 1e-6 * first.Faces[n]) << "face value " << n;
    }
  }
  std::printf("%d random cases: %d without thick or opaque voxels, largest |imbalance| %.3e; with "
              "them, %.3e\n",
    cases - first, thinCases, worstThinImbalance, worstImbalance);
}
