// SPDX-License-Identifier: BSD-3-Clause
// Physical invariants of the flat global cube: energy balance, the infinite-medium limit, no light
// through a one-voxel opaque wall, agreement with the independent Monte Carlo reference.
#include "MonteCarlo.h"
#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

using namespace globalcube;

namespace
{
bool HasOpaqueVoxels(const Medium& medium)
{
  return std::any_of(medium.Extinction.begin(), medium.Extinction.end(),
    [](float sigma) { return std::isinf(sigma); });
}
} // namespace

TEST(Invariants, EnergyBalanceOnEverySceneWithoutOpaqueSurfaces)
{
  int checked = 0;
  for (const auto& entry : SceneLibrary::GetDescriptions())
  {
    const Medium medium = ToMedium(SceneLibrary::Make(entry.first, 12));
    if (HasOpaqueVoxels(medium))
    {
      continue;
    }
    const SolverResult result = test::SolveOnTestBackend(medium, 8, 1e-6);
    ASSERT_TRUE(result.Converged) << entry.first;
    EXPECT_LT(test::EnergyImbalance(result), 1e-3)
      << entry.first << ": emitted " << result.EmittedPower[0] << ", absorbed "
      << result.AbsorbedPower[0] << ", escaped " << result.EscapedPower[0];
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

TEST(Invariants, EnergyBalanceWithAnisotropicScattering)
{
  // Strongly different face values (g = 0.7 and -0.4): a neighbour sees the face its ray enters
  // by while the voxel's bookkeeping spreads what it sends over its faces by projected area; the
  // conservative gather (TransportBalance.h) closes that gap face by face.
  for (double g : { 0.7, -0.4 })
  {
    const Medium medium =
      ToMedium(SceneLibrary::Make("scattering-cube", 12, { { "albedo", 0.8 }, { "g", g } }));
    const SolverResult result = test::SolveOnTestBackend(medium, 8, 1e-6);
    ASSERT_TRUE(result.Converged);
    EXPECT_LT(test::EnergyImbalance(result), 1e-3) << "g " << g;
  }
}

TEST(Invariants, EnergyBalanceNextToOpaqueSurfaces)
{
  // The near field of an opaque surface is where the gather is least reciprocal (docs/method.md
  // §6): the correction departs from one there, the balance holds, and the absorbed power is the
  // Monte Carlo walk's.
  for (const char* name : { "haze-block", "wall" })
  {
    const Medium medium = ToMedium(SceneLibrary::Make(name, 12));
    const SolverResult result = test::SolveOnTestBackend(medium, 8, 1e-6);
    ASSERT_TRUE(result.Converged) << name;
    std::printf("%s 12^3, R = 8: transport correction %.4f .. %.4f, balance %.2e\n", name,
      result.SmallestTransportCorrection, result.LargestTransportCorrection,
      test::EnergyImbalance(result));
    EXPECT_LT(test::EnergyImbalance(result), 1e-3) << name;
    EXPECT_LT(result.SmallestTransportCorrection, 0.99) << name;
    if (name == std::string("wall"))
    {
      MonteCarloSettings settings;
      settings.Histories = 4000000;
      settings.Seed = 5;
      MonteCarloResult walk;
      ASSERT_TRUE(MonteCarlo(medium, settings).Solve(walk));
      std::printf(
        "wall: absorbed %.5f, Monte Carlo %.5f\n", result.AbsorbedPower[0], walk.AbsorbedPower[0]);
      EXPECT_NEAR(result.AbsorbedPower[0], walk.AbsorbedPower[0], 0.01 * walk.AbsorbedPower[0]);
    }
  }
}

TEST(Invariants, DeepInsideALargeHomogeneousBoxSourceIsEmissionOverOneMinusAlbedo)
{
  // 24 mean free paths across (one per voxel); the centre is 12 from the boundary.
  for (double albedo : { 0.3, 0.7 })
  {
    const Medium medium = ToMedium(
      SceneLibrary::Make("scattering-cube", 24, { { "beta", 24.0 }, { "albedo", albedo } }));
    const SolverResult result = test::SolveOnTestBackend(medium, 8, 1e-6);
    ASSERT_TRUE(result.Converged);
    const double e = (1.0 - albedo) / M_PI;
    const double S =
      test::BoxMean(medium, result.Radiosity, { 0.45, 0.55, 0.45, 0.55, 0.45, 0.55 });
    EXPECT_NEAR(S, e / (1.0 - albedo), 1e-3 * e / (1.0 - albedo)) << "albedo " << albedo;
  }
}

TEST(Invariants, NoLightLeaksThroughAOneVoxelOpaqueWall)
{
  const Medium medium = ToMedium(SceneLibrary::Make("wall", 16));
  const SolverResult result = test::SolveOnTestBackend(medium, 8, 1e-6);
  const int wall = medium.GetExtent()[0] / 2;
  double lit = 0.0, dark = 0.0;
  for (int k = 0; k < 16; ++k)
  {
    for (int j = 0; j < 16; ++j)
    {
      for (int i = 0; i < 16; ++i)
      {
        const double g = result.IncidentRadiation[medium.Index(i, j, k)];
        (i < wall ? lit : dark) = std::max(i < wall ? lit : dark, i == wall ? 0.0 : g);
      }
    }
  }
  EXPECT_GT(lit, 0.0);
  EXPECT_LT(dark, 1e-9 * lit);
}

TEST(Invariants, GlobalCubeAgreesWithMonteCarloOnHazeBlock)
{
  const Medium medium = ToMedium(SceneLibrary::Make("haze-block", 24));
  const SolverResult cube = test::SolveOnTestBackend(medium, 32, 1e-5);
  MonteCarloSettings settings;
  settings.Histories = 4000000;
  settings.Seed = 2;
  MonteCarloResult reference;
  ASSERT_TRUE(MonteCarlo(medium, settings).Solve(reference));
  const double maximum =
    *std::max_element(reference.IncidentRadiation.begin(), reference.IncidentRadiation.end());
  double sum = 0.0;
  int count = 0;
  for (std::size_t v = 0; v < reference.IncidentRadiation.size(); ++v)
  {
    const double g = reference.IncidentRadiation[v];
    if (g > 0.01 * maximum && std::isfinite(medium.Extinction[v]))
    {
      const double relative = (cube.IncidentRadiation[v] - g) / g;
      sum += relative * relative;
      ++count;
    }
  }
  ASSERT_GT(count, 1000);
  std::cout << "haze-block 24^3, R = 32: RMS relative difference of G to Monte Carlo "
            << std::sqrt(sum / count) << " over " << count << " voxels\n";
  EXPECT_LT(std::sqrt(sum / count), 0.03);
}

TEST(Invariants, KrylovAccelerationReachesTheJacobiAnswerInFewerSweeps)
{
  // 12 mean free paths across, albedo 0.95: Jacobi's error shrinks by about 0.95 per sweep.
  const Medium medium =
    ToMedium(SceneLibrary::Make("scattering-cube", 12, { { "beta", 12.0 }, { "albedo", 0.95 } }));
  SolverSettings settings;
  settings.FrameBufferSize = 4;
  // Sweeps run in single precision: a relative update of 1e-6 is well above their round-off.
  settings.ConvergenceTolerance = 1e-6;
  settings.MaximumIterations = 5000;
  SolverResult jacobi, krylov;
  settings.Acceleration = SolverSettings::AccelerationType::Jacobi;
  ASSERT_TRUE(FlatSolver(medium, settings).Solve(jacobi));
  settings.Acceleration = SolverSettings::AccelerationType::Krylov;
  ASSERT_TRUE(FlatSolver(medium, settings).Solve(krylov));
  ASSERT_TRUE(jacobi.Converged);
  ASSERT_TRUE(krylov.Converged);
  EXPECT_TRUE(krylov.Accelerated);
  EXPECT_LT(krylov.Iterations * 3, jacobi.Iterations);
  double worst = 0.0;
  for (std::size_t n = 0; n < jacobi.Faces.size(); ++n)
  {
    worst = std::max<double>(worst, std::fabs(krylov.Faces[n] - jacobi.Faces[n]) / jacobi.Faces[n]);
  }
  // Jacobi stops when one sweep changes nothing by 1e-6, which leaves it up to about
  // 1e-6 / (1 - 0.95) = 2e-5 from the fixed point.
  EXPECT_LT(worst, 1e-4);
  for (const RelaxationStep& step : jacobi.Steps)
  {
    EXPECT_TRUE(std::isfinite(step.MaxUpdate));
  }
  // Jacobi's update shrinks monotonically after the first sweeps.
  for (std::size_t s = 3; s < jacobi.Steps.size(); ++s)
  {
    EXPECT_LE(jacobi.Steps[s].MaxUpdate, jacobi.Steps[s - 1].MaxUpdate * (1.0 + 1e-6)) << s;
  }
}

TEST(Invariants, TheErrorEstimateIsTheRemainingErrorOfGInItsOrder)
{
  // Albedo 0.9, a few mean free paths across: Jacobi converges slowly enough to stop it early.
  const Medium medium =
    ToMedium(SceneLibrary::Make("scattering-cube", 12, { { "beta", 4.0 }, { "albedo", 0.9 } }));
  SolverSettings settings;
  settings.FrameBufferSize = 4;
  settings.Acceleration = SolverSettings::AccelerationType::Jacobi;
  settings.ConvergenceTolerance = 1e-6;
  settings.MaximumIterations = 5000;
  SolverResult converged;
  ASSERT_TRUE(FlatSolver(medium, settings)
                .Solve(converged, FlatSolver::ProgressCallback(), test::TestBackend()));
  ASSERT_TRUE(converged.Converged);
  double total = 0.0;
  for (float g : converged.IncidentRadiation)
  {
    total += g;
  }
  for (int sweeps : { 4, 8, 16 })
  {
    settings.MaximumIterations = sweeps;
    SolverResult stopped;
    ASSERT_TRUE(FlatSolver(medium, settings)
                  .Solve(stopped, FlatSolver::ProgressCallback(), test::TestBackend()));
    EXPECT_FALSE(stopped.Converged);
    double error = 0.0;
    for (std::size_t n = 0; n < stopped.IncidentRadiation.size(); ++n)
    {
      error += std::fabs(stopped.IncidentRadiation[n] - converged.IncidentRadiation[n]);
    }
    error /= total;
    std::cout << sweeps << " sweeps: error of G " << error << ", estimated "
              << stopped.ErrorEstimate << "\n";
    // An estimate a user can read as "about x% in G": not below the error, nor far above it.
    EXPECT_GE(stopped.ErrorEstimate, 0.8 * error) << sweeps;
    EXPECT_LE(stopped.ErrorEstimate, 10.0 * error) << sweeps;
  }
}

namespace
{
/// What every high-albedo run must show: converged, finite, non-negative, nothing created.
void ExpectStable(const SolverResult& result, const std::string& what)
{
  ASSERT_TRUE(result.Converged) << what;
  for (const std::vector<float>* values : { &result.Faces, &result.IncidentRadiation })
  {
    for (float value : *values)
    {
      ASSERT_TRUE(std::isfinite(value) && value >= 0.0f) << what;
    }
  }
  // No energy created or lost: at albedo near 1 nearly all the emitted power escapes, after many
  // scatterings through thick voxels whose side faces their neighbours hide (the escape goes
  // through the same face slots as the gather, TransportBalance.h).
  EXPECT_LE(result.AbsorbedPower[0], result.EmittedPower[0] * (1.0 + 1e-3)) << what;
  EXPECT_LT(test::EnergyImbalance(result), 1e-3) << what;
}

SolverResult SolveWith(
  const Medium& medium, SolverSettings::AccelerationType acceleration, int frameBufferSize)
{
  SolverSettings settings;
  settings.FrameBufferSize = frameBufferSize;
  settings.ConvergenceTolerance = 1e-6;
  settings.MaximumIterations = 5000;
  settings.Acceleration = acceleration;
  SolverResult result;
  EXPECT_TRUE(FlatSolver(medium, settings)
                .Solve(result, FlatSolver::ProgressCallback(), test::TestBackend()));
  return result;
}
} // namespace

TEST(Invariants, AlbedoNearOneInAThickBoxReachesTheJacobiAnswerWithDiffusionAcceleration)
{
  // 16 mean free paths across (one per voxel): at albedo 0.99 and 0.999 Jacobi needs hundreds of
  // sweeps; GMRES preconditioned by diffusion reaches the same fixed point in a few tens.
  for (double albedo : { 0.99, 0.999 })
  {
    const std::string what = "albedo " + std::to_string(albedo);
    const Medium medium = ToMedium(
      SceneLibrary::Make("scattering-cube", 16, { { "beta", 16.0 }, { "albedo", albedo } }));
    const SolverResult jacobi = SolveWith(medium, SolverSettings::AccelerationType::Jacobi, 2);
    const SolverResult diffusion =
      SolveWith(medium, SolverSettings::AccelerationType::Diffusion, 2);
    ExpectStable(jacobi, what + " Jacobi");
    ExpectStable(diffusion, what + " diffusion");
    EXPECT_TRUE(diffusion.Preconditioned) << what;
    EXPECT_LE(diffusion.Iterations, 20) << what;
    EXPECT_LT(diffusion.Iterations * 5, jacobi.Iterations) << what;
    // Jacobi stops when a sweep changes nothing by 1e-6; its error is then about
    // 1e-6 rho / (1 - rho) for its measured contraction rho per sweep.
    const std::size_t last = jacobi.Steps.size() - 1;
    const double rho = jacobi.Steps[last].MaxUpdate / jacobi.Steps[last - 1].MaxUpdate;
    ASSERT_LT(rho, 1.0) << what;
    const double bound = 2e-6 / (1.0 - rho) + 1e-5; // and single-precision sweeps
    double worst = 0.0;
    for (std::size_t n = 0; n < jacobi.Faces.size(); ++n)
    {
      worst =
        std::max<double>(worst, std::fabs(diffusion.Faces[n] - jacobi.Faces[n]) / jacobi.Faces[n]);
    }
    EXPECT_LT(worst, bound) << what << ", Jacobi's contraction " << rho;
    // Jacobi's update shrinks monotonically after the first sweeps, to the resolution of the
    // faces it is measured on: they are single precision, a relative change known to one unit
    // in the last place (2^-23), and the OpenGL backend sums its gathers in single precision.
    for (std::size_t n = 3; n < jacobi.Steps.size(); ++n)
    {
      EXPECT_LE(jacobi.Steps[n].MaxUpdate,
        jacobi.Steps[n - 1].MaxUpdate * (1.0 + 1e-6) + std::ldexp(1.0, -23))
        << n;
    }
    std::printf("albedo %g: Jacobi %d sweeps, diffusion-preconditioned GMRES %d, largest "
                "difference %.2e (bound %.2e)\n",
      albedo, jacobi.Iterations, diffusion.Iterations, worst, bound);
  }
}

TEST(Invariants, DeepInsideAVeryThickBoxAtAlbedoNearOneSourceIsEmissionOverOneMinusAlbedo)
{
  // The centre lies 80 (albedo 0.99) and 192 (0.999) mean free paths from the boundary, about 14
  // and 10 diffusion lengths 1 / sqrt(3 (1 - a)): S there is the infinite-medium e / (1 - a).
  // (Opacity is single precision: 16 mean free paths per voxel is about the most it resolves.)
  const std::array<std::array<double, 3>, 2> cases = { { { 0.99, 16, 10 }, { 0.999, 24, 16 } } };
  for (const auto& c : cases)
  {
    const double albedo = c[0];
    const int size = static_cast<int>(c[1]);
    const std::string what = "albedo " + std::to_string(albedo);
    const Medium medium = ToMedium(SceneLibrary::Make(
      "scattering-cube", size, { { "beta", size * c[2] }, { "albedo", albedo } }));
    const SolverResult result = SolveWith(medium, SolverSettings::AccelerationType::Auto, 2);
    ExpectStable(result, what);
    const double e = (1.0 - albedo) / M_PI;
    const double S =
      test::BoxMean(medium, result.Radiosity, { 0.45, 0.55, 0.45, 0.55, 0.45, 0.55 });
    EXPECT_NEAR(S, e / (1.0 - albedo), 1e-3 * e / (1.0 - albedo)) << what;
    std::printf("albedo %g, %g mean free paths per voxel: %d sweeps (%s), centre S (1 - a) / e "
                "= %.6f\n",
      albedo, c[2], result.Iterations, result.Accelerated ? "GMRES" : "Jacobi",
      S * (1.0 - albedo) / e);
  }
}

TEST(Invariants, ColourChannelsAreIndependentGrayProblems)
{
  // An RGB medium whose channels differ in albedo and extinction: every channel must be exactly the
  // gray solve of that channel's properties.
  const Medium gray = ToMedium(SceneLibrary::Make("wall", 8));
  Medium rgb(gray.GetExtent(), gray.GetSpacing(), 3);
  std::array<Medium, 3> channels = { gray, gray, gray };
  for (std::size_t v = 0; v < gray.GetNumberOfVoxels(); ++v)
  {
    channels[1].Albedo[v] = 0.5f * gray.Albedo[v];
    channels[2].Extinction[v] = 3.0f * gray.Extinction[v];
    channels[2].Emission[v] = 2.0f * gray.Emission[v];
    for (int c = 0; c < 3; ++c)
    {
      rgb.Extinction[3 * v + c] = channels[c].Extinction[v];
      rgb.Albedo[3 * v + c] = channels[c].Albedo[v];
      rgb.Emission[3 * v + c] = channels[c].Emission[v];
    }
  }
  SolverSettings settings;
  settings.FrameBufferSize = 4;
  settings.ConvergenceTolerance = 1e-6;
  settings.Acceleration = SolverSettings::AccelerationType::Jacobi;
  SolverResult colour;
  ASSERT_TRUE(FlatSolver(rgb, settings).Solve(colour));
  for (int c = 0; c < 3; ++c)
  {
    SolverResult single;
    ASSERT_TRUE(FlatSolver(channels[c], settings).Solve(single));
    // Jacobi runs until every channel has converged, so the colour run may take more sweeps.
    for (std::size_t v = 0; v < gray.GetNumberOfVoxels(); ++v)
    {
      EXPECT_NEAR(colour.IncidentRadiation[3 * v + c], single.IncidentRadiation[v],
        1e-5 * single.IncidentRadiation[v] + 1e-30)
        << "channel " << c << " voxel " << v;
    }
  }
}
