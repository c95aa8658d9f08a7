// SPDX-License-Identifier: BSD-3-Clause
// The effects analysis (docs/method.md §7d, Effects.h): each shortcut gives the full model's
// answer on a scene that allows it, and the analysis keeps the full model on a scene made to
// defeat it.
#include "Effects.h"
#include "HierarchicalSolver.h"
#include "CoreTestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace globalcube;

namespace
{
SolverResult SolveScene(const Medium& medium, const SolverSettings& settings)
{
  SolverResult result;
  EXPECT_TRUE(HierarchicalSolver(medium, settings).Solve(result));
  EXPECT_TRUE(result.Converged);
  return result;
}

SolverSettings Tight()
{
  SolverSettings settings;
  settings.FrameBufferSize = 4;
  settings.ConvergenceTolerance = 1e-6;
  return settings;
}

/// The largest |a - b| / |b| over values of at least 1e-6 of @p b's largest (printed).
double LargestDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  EXPECT_EQ(a.size(), b.size());
  const float largest = *std::max_element(b.begin(), b.end());
  double worst = 0.0;
  for (std::size_t n = 0; n < b.size(); ++n)
  {
    if (b[n] >= 1e-6f * largest)
    {
      worst = std::max(worst, std::fabs(static_cast<double>(a[n]) - b[n]) / b[n]);
    }
  }
  std::printf("largest relative difference %.3e\n", worst);
  return worst;
}

bool Says(const SolverResult& result, const std::string& text)
{
  return result.Effects.find(text) != std::string::npos;
}

/// Haze (optical thickness 0.3 per voxel, albedo 0.6) in a ball around the centre of an n^3 grid
/// that is otherwise empty, lit by one opaque, black, emitting voxel beside it.
Medium HazeBallInVacuum(int n)
{
  Medium medium({ n, n, n }, { 1, 1, 1 }, 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = i - 0.5 * (n - 1), y = j - 0.5 * (n - 1), z = k - 0.5 * (n - 1);
        if (x * x + y * y + z * z < 0.1 * n * n)
        {
          medium.Extinction[medium.Index(i, j, k)] = 0.3f;
          medium.Albedo[medium.Index(i, j, k)] = 0.6f;
        }
      }
    }
  }
  const std::size_t lamp = medium.Index(1, n / 2, n / 2);
  medium.Extinction[lamp] = INFINITY;
  medium.Albedo[lamp] = 0.0f;
  medium.Emission[lamp] = 1.0f;
  return medium;
}
} // namespace

TEST(Effects, IdenticalChannelsAreSolvedAsOneWithTheThreeChannelAnswer)
{
  const Medium rgb = IdenticalChannels(ToMedium(SceneLibrary::Make("haze-block", 8)), 3);
  SolverSettings full = Tight();
  full.Shortcuts.GrayChannels = false;
  const SolverResult shortcut = SolveScene(rgb, Tight());
  const SolverResult reference = SolveScene(rgb, full);
  EXPECT_TRUE(Says(shortcut, "3 identical channels: solved as one")) << shortcut.Effects;
  EXPECT_TRUE(Says(reference, "all solved (GrayChannels off)")) << reference.Effects;
  ASSERT_EQ(shortcut.Channels, 3);
  EXPECT_LT(LargestDifference(shortcut.Faces, reference.Faces), 1e-6);
  EXPECT_LT(LargestDifference(shortcut.IncidentRadiation, reference.IncidentRadiation), 1e-6);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(
      shortcut.AbsorbedPower[c], reference.AbsorbedPower[c], 1e-6 * reference.AbsorbedPower[c]);
  }
  // One voxel's blue albedo differs: three channels are solved, and blue differs from red.
  Medium tinted = rgb;
  tinted.Albedo[tinted.Index(4, 4, 1) * 3 + 2] = 0.1f;
  const SolverResult differing = SolveScene(tinted, Tight());
  EXPECT_TRUE(Says(differing, "RGB (3 channels differ)")) << differing.Effects;
  const std::size_t v = tinted.Index(4, 4, 1);
  EXPECT_NE(differing.Radiosity[v * 3 + 2], differing.Radiosity[v * 3]);
}

TEST(Effects, OnlyScatteringVoxelsRelaxWithTheFullModelsAnswer)
{
  const Medium medium = HazeBallInVacuum(10);
  const SolverResult shortcut = SolveScene(medium, Tight());
  SolverSettings full = Tight();
  full.Shortcuts.ScatteringReceivers = false;
  const SolverResult reference = SolveScene(medium, full);
  EXPECT_TRUE(Says(shortcut, "only they gather in it")) << shortcut.Effects;
  EXPECT_FALSE(Says(reference, "only they gather in it")) << reference.Effects;
  // Both relax to 1e-6 from different sweeps: they agree to about that over 1 - albedo.
  EXPECT_LT(LargestDifference(shortcut.Faces, reference.Faces), 1e-5);
  EXPECT_LT(LargestDifference(shortcut.IncidentRadiation, reference.IncidentRadiation), 1e-5);
  EXPECT_NEAR(shortcut.AbsorbedPower[0], reference.AbsorbedPower[0], 1e-5);
  EXPECT_NEAR(shortcut.EscapedPower[0], reference.EscapedPower[0], 1e-5);
  // The relaxation gathered the scattering voxels only.
  const std::size_t scattering = ScatteringVoxels(medium).size();
  ASSERT_LT(scattering, medium.GetNumberOfVoxels() / 2);
  EXPECT_EQ(shortcut.Steps.front().Elements, scattering);
  EXPECT_EQ(shortcut.Steps.back().Elements, medium.GetNumberOfVoxels());

  // Without G in the empty voxels: the same G elsewhere, and a mask that says where.
  SolverSettings nonEmpty = Tight();
  nonEmpty.IncidentRadiationEverywhere = false;
  const SolverResult partial = SolveScene(medium, nonEmpty);
  ASSERT_EQ(partial.IncidentRadiationComputed.size(), medium.GetNumberOfVoxels());
  for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
  {
    const bool empty = medium.Extinction[v] == 0.0f;
    EXPECT_EQ(partial.IncidentRadiationComputed[v], empty ? 0 : 1) << v;
    if (!empty)
    {
      EXPECT_EQ(partial.IncidentRadiation[v], shortcut.IncidentRadiation[v]) << v;
    }
  }
  EXPECT_EQ(partial.Steps.back().Elements, NonEmptyVoxels(medium).size());

  // Where (nearly) every voxel scatters the analysis keeps the full model.
  const SolverResult dense =
    SolveScene(ToMedium(SceneLibrary::Make("scattering-cube", 6, { { "beta", 6.0 } })), Tight());
  EXPECT_FALSE(Says(dense, "only they gather in it")) << dense.Effects;
}

TEST(Effects, NothingScatteringIsOneTransportPass)
{
  Medium medium = HazeBallInVacuum(8);
  std::fill(medium.Albedo.begin(), medium.Albedo.end(), 0.0f);
  const SolverResult shortcut = SolveScene(medium, Tight());
  SolverSettings full = Tight();
  full.Shortcuts.ScatteringReceivers = false;
  const SolverResult reference = SolveScene(medium, full);
  EXPECT_TRUE(Says(shortcut, "no scattering: one transport pass")) << shortcut.Effects;
  EXPECT_EQ(shortcut.Iterations, 1);
  EXPECT_EQ(reference.Iterations, 1);
  EXPECT_LT(LargestDifference(shortcut.IncidentRadiation, reference.IncidentRadiation), 1e-6);
  EXPECT_LT(LargestDifference(shortcut.Faces, reference.Faces), 1e-6);
}

TEST(Effects, ThinVoxelsKeepOneIsotropicValueAndThickOnesSix)
{
  // 0.01 mean free paths per voxel: the per-face shading weighs the faces by 1 - P_u, 0.6%.
  const Medium thin =
    ToMedium(SceneLibrary::Make("scattering-cube", 8, { { "beta", 0.08 }, { "albedo", 0.9 } }));
  SolverSettings full = Tight();
  full.Shortcuts.IsotropicThinVoxels = false;
  const SolverResult shortcut = SolveScene(thin, Tight());
  const SolverResult reference = SolveScene(thin, full);
  EXPECT_TRUE(Says(shortcut, "no optically thick voxel: one isotropic value per voxel"))
    << shortcut.Effects;
  EXPECT_TRUE(Says(reference, "six per-face values in every voxel")) << reference.Effects;
  // The isotropic value is the thin limit of the six: they differ by that weight times the
  // faces' spread.
  EXPECT_LT(LargestDifference(shortcut.Radiosity, reference.Radiosity), 2e-5);
  EXPECT_LT(LargestDifference(shortcut.IncidentRadiation, reference.IncidentRadiation), 2e-5);
  // One mean free path per voxel: every voxel has its six values.
  const SolverResult thick =
    SolveScene(ToMedium(SceneLibrary::Make("scattering-cube", 8, { { "beta", 8.0 } })), Tight());
  EXPECT_TRUE(Says(thick, "six per-face values in 512 optically thick or opaque voxels"))
    << thick.Effects;
}

TEST(Effects, ThePhaseFunctionOnlyWhereAnAnisotropyIsSet)
{
  const Medium isotropic = ToMedium(SceneLibrary::Make("scattering-cube", 6, { { "beta", 6.0 } }));
  SolverSettings full = Tight();
  full.Shortcuts.IsotropicPhase = false;
  const SolverResult shortcut = SolveScene(isotropic, Tight());
  const SolverResult reference = SolveScene(isotropic, full);
  EXPECT_TRUE(Says(shortcut, "isotropic phase (no Anisotropy)")) << shortcut.Effects;
  EXPECT_TRUE(Says(reference, "phase tables everywhere")) << reference.Effects;
  EXPECT_LT(LargestDifference(shortcut.Faces, reference.Faces), 1e-6);
  // One voxel with g = 0.5: the phase function there.
  Medium forward = isotropic;
  forward.Anisotropy[forward.Index(3, 3, 3)] = 0.5f;
  const SolverResult anisotropic = SolveScene(forward, Tight());
  EXPECT_TRUE(Says(anisotropic, "Henyey-Greenstein phase in 1 voxels")) << anisotropic.Effects;
  EXPECT_GT(LargestDifference(anisotropic.Faces, shortcut.Faces), 1e-4);
}

TEST(Effects, TheDirectLightWhereTheEmissionIsCompactAndTheSummarySaysWhy)
{
  // A point source (one emitting voxel) calls for the direct light; an isothermal medium (every
  // voxel emits) does not; On and Off force it either way. The run's effects say which and why.
  const Medium compact = ToMedium(SceneLibrary::Make("point-source", 9, { { "c", 0.0 } }));
  const Medium spread = ToMedium(SceneLibrary::Make("isothermal-cube", 8));
  SolverSettings settings;
  settings.FrameBufferSize = 2;
  const EffectsAnalysis point = AnalyseEffects(compact);
  const EffectsAnalysis isothermal = AnalyseEffects(spread);
  EXPECT_EQ(point.Emitting, 1u);
  EXPECT_EQ(point.PowerCarriers, 1u);
  EXPECT_EQ(isothermal.Emitting, isothermal.Voxels);
  EXPECT_TRUE(UsesDirectLight(settings, point));
  EXPECT_FALSE(UsesDirectLight(settings, isothermal));
  settings.DirectLight = DirectLighting::Off;
  EXPECT_FALSE(UsesDirectLight(settings, point));
  settings.DirectLight = DirectLighting::On;
  EXPECT_TRUE(UsesDirectLight(settings, isothermal));

  settings.DirectLight = DirectLighting::Auto;
  const SolverResult direct = SolveScene(compact, settings);
  EXPECT_TRUE(direct.Direct.Ran);
  EXPECT_EQ(direct.Direct.Emitters, 1u);
  EXPECT_NE(direct.Effects.find("direct light from 1 emitting voxels by rays aimed at them "
                                "(compact emission: 90% of it in 1 voxels)"),
    std::string::npos)
    << direct.Effects;
  const SolverResult gathered = SolveScene(spread, settings);
  EXPECT_FALSE(gathered.Direct.Ran);
  EXPECT_NE(gathered.Effects.find("the emitters gathered by the global cube (spread emission"),
    std::string::npos)
    << gathered.Effects;
}
