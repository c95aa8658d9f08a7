// SPDX-License-Identifier: BSD-3-Clause
// The global cube against the Monte Carlo walk of the same voxel medium (docs/accuracy.md,
// "Against the voxel medium"): the model's error in G falls as the grid is refined, and on
// haze-block as R grows from 4 to 8; at 24^3 haze-block is within 2%, with isotropic and with
// anisotropic scattering, whose effect on G the global cube reproduces.
#include "HierarchicalSolver.h"
#include "Medium.h"
#include "MonteCarlo.h"
#include "SceneLibrary.h"
#include "TestHelpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

using namespace globalcube;

namespace
{
/// The Monte Carlo truth of a scene: G per voxel and its standard error (fixed seed).
struct Truth
{
  Medium TheMedium;
  MonteCarloResult Walk;
};

Truth WalkScene(const std::string& scene, int size, long long histories,
  const std::map<std::string, double>& parameters = std::map<std::string, double>())
{
  Truth truth{ ToMedium(SceneLibrary::Make(scene, size, parameters)), {} };
  MonteCarloSettings settings;
  settings.Histories = histories;
  settings.Seed = 11;
  EXPECT_TRUE(MonteCarlo(truth.TheMedium, settings).Solve(truth.Walk));
  return truth;
}

/// The global cube's defaults but for R, the direct light and a tolerance below the model's error.
SolverResult SolveAt(
  const Medium& medium, int frameBufferSize, DirectLighting direct = DirectLighting::Auto)
{
  SolverSettings settings;
  settings.FrameBufferSize = frameBufferSize;
  settings.DirectLight = direct;
  settings.ConvergenceTolerance = 1e-5;
  SolverResult result;
  EXPECT_TRUE(HierarchicalSolver(medium, settings)
                .Solve(result, FlatSolver::ProgressCallback(), test::TestBackend()));
  return result;
}

/// The model's error against the walk (MeasureAgainstWalk: translucent voxels, the walk's own
/// statistical error subtracted in quadrature), printed with its parts.
double ModelError(const Truth& truth, const SolverResult& result, const char* what)
{
  const WalkDistance distance =
    MeasureAgainstWalk(truth.TheMedium, truth.Walk, result.IncidentRadiation);
  std::printf("%-28s RMS %.4f (walk's own %.4f): model %.4f\n", what, distance.Raw,
    distance.WalkError, distance.GetEstimateError());
  return distance.GetEstimateError();
}
} // namespace

TEST(MonteCarloAgreement, HazeBlockErrorFallsWithTheGridAndWithR)
{
  // At 8^3 the direct light's near field is gathered as finely at R = 4 as at R = 8 (its
  // sub-rays), so that both stand on the model's floor there; R = 2 does not.
  const Truth coarse = WalkScene("haze-block", 8, 4000000);
  const Truth fine = WalkScene("haze-block", 16, 10000000);
  const Truth finer = WalkScene("haze-block", 24, 20000000);
  const double coarseR2 = ModelError(coarse, SolveAt(coarse.TheMedium, 2), "haze-block 8^3 R 2");
  const double coarseR4 = ModelError(coarse, SolveAt(coarse.TheMedium, 4), "haze-block 8^3 R 4");
  const double coarseR8 = ModelError(coarse, SolveAt(coarse.TheMedium, 8), "haze-block 8^3 R 8");
  const double fineR8 = ModelError(fine, SolveAt(fine.TheMedium, 8), "haze-block 16^3 R 8");
  const double finerR8 = ModelError(finer, SolveAt(finer.TheMedium, 8), "haze-block 24^3 R 8");
  EXPECT_LT(coarseR4, coarseR2);
  EXPECT_LT(coarseR8, coarseR2);
  EXPECT_LT(fineR8, coarseR8);
  EXPECT_LT(finerR8, fineR8);
  // The values docs/accuracy.md reports (the walks have fixed seeds).
  EXPECT_LT(fineR8, 0.022);
  EXPECT_LT(finerR8, 0.02);
}

TEST(MonteCarloAgreement, AnisotropicScatteringAsTheWalkHasIt)
{
  // What a Henyey-Greenstein g changes in G, the global cube's change against the walk's, on
  // haze-block 16^3: the change is the walk's g run less its isotropic one, the part of the global
  // cube's along it is the share of the effect it reproduces (six face values alone reproduce
  // about half of it; the lobes of the first scattering, FirstScattering.h, nearly all).
  const long long histories = 10000000;
  const Truth isotropic = WalkScene("haze-block", 16, histories);
  const SolverResult isotropicCube = SolveAt(isotropic.TheMedium, 8);
  for (double g : { 0.6, -0.5 })
  {
    const Truth truth = WalkScene("haze-block", 16, histories, { { "g", g } });
    const SolverResult cube = SolveAt(truth.TheMedium, 8);
    double along = 0.0;
    double walkSquares = 0.0;
    double residualSquares = 0.0;
    double reference = 0.0;
    for (std::size_t v = 0; v < truth.Walk.IncidentRadiation.size(); ++v)
    {
      if (std::isinf(truth.TheMedium.Extinction[v]))
      {
        continue;
      }
      const double walkChange =
        truth.Walk.IncidentRadiation[v] - isotropic.Walk.IncidentRadiation[v];
      const double cubeChange =
        static_cast<double>(cube.IncidentRadiation[v]) - isotropicCube.IncidentRadiation[v];
      along += walkChange * cubeChange;
      walkSquares += walkChange * walkChange;
      residualSquares += (cubeChange - walkChange) * (cubeChange - walkChange);
      reference += truth.Walk.IncidentRadiation[v] * truth.Walk.IncidentRadiation[v];
    }
    const double share = along / walkSquares;
    const double residual = std::sqrt(residualSquares / reference);
    std::printf("haze-block 16^3 g %+.1f: the walk's change of G %.4f RMS, the global cube's "
                "share of it %.3f, what it misses %.4f RMS\n",
      g, std::sqrt(walkSquares / reference), share, residual);
    EXPECT_GT(share, 0.9) << "g " << g;
    EXPECT_LT(share, 1.1) << "g " << g;
    EXPECT_LT(residual, 0.006) << "g " << g;
  }
  for (double g : { 0.6, -0.5 })
  {
    const Truth truth = WalkScene("haze-block", 24, 20000000, { { "g", g } });
    const std::string what = "haze-block 24^3 g " + std::to_string(g).substr(0, 4) + " R 8";
    EXPECT_LT(ModelError(truth, SolveAt(truth.TheMedium, 8), what.c_str()), 0.02) << "g " << g;
  }
}

TEST(MonteCarloAgreement, WallErrorFallsWithTheGrid)
{
  // The global cube alone: on the wall the direct pass scales its emitters' light to conserve it
  // (DirectLightCorrection), a bias of its own that docs/accuracy.md measures.
  const Truth coarse = WalkScene("wall", 8, 4000000);
  const Truth fine = WalkScene("wall", 16, 10000000);
  const double coarseR8 = ModelError(
    coarse, SolveAt(coarse.TheMedium, 8, DirectLighting::Off), "wall 8^3 R 8, no direct pass");
  const double fineR8 = ModelError(
    fine, SolveAt(fine.TheMedium, 8, DirectLighting::Off), "wall 16^3 R 8, no direct pass");
  EXPECT_LT(fineR8, coarseR8);
  EXPECT_LT(fineR8, 0.025);
}
