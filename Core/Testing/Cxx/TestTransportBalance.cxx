// SPDX-License-Identifier: BSD-3-Clause
// The conservative gather (TransportBalance.h): its backward gather is the transpose of the
// sweep's collided power, and its correction nearly vanishes where the transport is reciprocal;
// its backward pass reports its progress and stops inside when asked to.
// (The energy balance it gives is in TestInvariants, TestHardCases and TestRandomizedCases.)
#include "CellModel.h"
#include "CoreTestHelpers.h"
#include "CpuSweep.h"
#include "CubeTables.h"
#include "FlatSolver.h"
#include "Medium.h"
#include "PhaseTables.h"
#include "SceneLibrary.h"
#include "TransportBalance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace globalcube;

namespace
{
/// A medium with every kind of voxel: empty, thin, thick, opaque (no emission, no scattering).
Medium MixedMedium(int channels, std::mt19937& random)
{
  Medium medium({ 6, 5, 7 }, { 1.0, 1.3, 0.8 }, channels);
  std::uniform_int_distribution<int> kind(0, 3);
  std::uniform_real_distribution<float> thickness(0.0f, 1.0f);
  for (float& sigma : medium.Extinction)
  {
    switch (kind(random))
    {
      case 0:
        sigma = 0.0f;
        break;
      case 1:
        sigma = 0.02f * thickness(random);
        break;
      case 2:
        sigma = 0.1f + 3.0f * thickness(random);
        break;
      default:
        sigma = INFINITY;
    }
  }
  return medium;
}
} // namespace

TEST(TransportBalance, BackwardGatherIsTheTransposeOfTheSweep)
{
  // Without emission or scattering a sweep's absorbed power is exactly the power it collected
  // from the loaded faces x, as the gathers see them (TransportBalance::Show): the backward
  // gather says that is sum_f shown_f W_f. Random faces on a random medium check every ray, slot
  // and channel.
  std::mt19937 random(7);
  for (int channels : { 1, 3 })
  {
    SCOPED_TRACE(std::to_string(channels) + " channel(s)");
    const Medium medium = MixedMedium(channels, random);
    const CubeTables tables(4, medium.GetSpacing(), medium.GetExtent());
    PhaseTables phase(tables);
    phase.Prepare(medium.Anisotropy);
    const CellModel cell(tables, &phase);
    const TransportBalance balance = BalanceTransport(medium, tables, cell);
    std::vector<double> collection;
    std::vector<double> escape;
    GatherBackwards(medium, tables, cell, collection, escape);
    const SweepContext context = { medium, tables, phase, cell, balance };
    std::vector<float> faces(medium.GetNumberOfVoxels() * FaceCount * channels);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    for (float& face : faces)
    {
      face = value(random);
    }
    std::unique_ptr<SweepOperator> sweep = MakeCpuSweep(context);
    sweep->LoadFaces(faces);
    SweepTally tally;
    ASSERT_TRUE(sweep->Sweep({}, tally));
    SweepOutputs outputs;
    sweep->StoreOutputs(outputs);
    std::vector<float> shown;
    balance.Show(faces, shown);
    for (int c = 0; c < channels; ++c)
    {
      double collected = 0.0;
      double transposed = 0.0;
      for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
      {
        collected += outputs.Absorbed[v * channels + c];
        for (int f = 0; f < FaceCount; ++f)
        {
          const std::size_t n = (v * FaceCount + f) * channels + c;
          transposed += shown[n] * collection[n];
        }
      }
      ASSERT_GT(collected, 0.0);
      EXPECT_NEAR(transposed, collected, 1e-5 * collected) << "channel " << c;
    }
  }
}

TEST(TransportBalance, WhatIsCollectedAndEscapesIsWhatLeaves)
{
  // For any faces S: every opaque face, and every translucent voxel as a whole, is seen by the
  // gathers and the escape with exactly the power the cell model lets it send (sum_f P_f S_f).
  std::mt19937 random(11);
  const Medium medium = MixedMedium(1, random);
  const CubeTables tables(4, medium.GetSpacing(), medium.GetExtent());
  const CellModel cell(tables);
  const TransportBalance balance = BalanceTransport(medium, tables, cell);
  std::vector<double> collection;
  std::vector<double> escape;
  GatherBackwards(medium, tables, cell, collection, escape);
  std::vector<float> faces(medium.GetNumberOfVoxels() * FaceCount);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  for (float& face : faces)
  {
    face = value(random);
  }
  std::vector<float> shown;
  balance.Show(faces, shown);
  int opaque = 0;
  int translucent = 0;
  for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
  {
    const float sigma = medium.Extinction[v];
    const CellModel::PowerWeights power = cell.GetPowerWeights(sigma);
    double sent = 0.0;
    double seen = 0.0;
    for (int f = 0; f < FaceCount; ++f)
    {
      const std::size_t n = v * FaceCount + f;
      const double faceSent = power.PerFace[f] * faces[n];
      const double faceSeen = (collection[n] + escape[n]) * shown[n];
      if (std::isinf(sigma))
      {
        EXPECT_NEAR(faceSeen, faceSent, 1e-6 * faceSent) << "voxel " << v << " face " << f;
      }
      sent += faceSent;
      seen += faceSeen;
    }
    if (std::isinf(sigma))
    {
      ++opaque;
    }
    else if (sigma > 0.0f)
    {
      EXPECT_NEAR(seen, sent, 1e-6 * sent) << "voxel " << v;
      ++translucent;
    }
  }
  EXPECT_GT(opaque, 10);
  EXPECT_GT(translucent, 10);
  EXPECT_GT(balance.SmallestCorrection, 0.0);
  EXPECT_TRUE(std::isfinite(balance.LargestCorrection));
}

TEST(TransportBalance, AUniformFieldStaysUniformInAHomogeneousMedium)
{
  // Deep in a homogeneous medium the gathers collect what a voxel sends, face by face up to the
  // sampling and as a whole exactly: a uniform field is shown as it is.
  const Medium medium =
    ToMedium(SceneLibrary::Make("scattering-cube", 12, { { "beta", 12.0 }, { "albedo", 0.9 } }));
  const CubeTables tables(4, medium.GetSpacing(), medium.GetExtent());
  const CellModel cell(tables);
  const TransportBalance balance = BalanceTransport(medium, tables, cell);
  const std::vector<float> uniform(medium.GetNumberOfVoxels() * FaceCount, 1.0f);
  std::vector<float> shown;
  balance.Show(uniform, shown);
  for (int f = 0; f < FaceCount; ++f)
  {
    EXPECT_NEAR(shown[medium.Index(6, 6, 6) * FaceCount + f], 1.0f, 1e-4) << "face " << f;
  }
}

TEST(TransportBalance, OpticallyThinMediaNeedAlmostNoCorrection)
{
  // Where every voxel is thin the gather is reciprocal up to its sampling: the correction stays
  // within 1e-3 of one (c - 1 is the transport's local reciprocity error).
  const Medium medium =
    ToMedium(SceneLibrary::Make("scattering-cube", 12, { { "beta", 0.5 }, { "albedo", 0.5 } }));
  const SolverResult result = test::Solve(medium, 8, 1e-6);
  ASSERT_TRUE(result.Converged);
  std::printf("thin scattering cube: correction %.6f .. %.6f\n", result.SmallestTransportCorrection,
    result.LargestTransportCorrection);
  EXPECT_GT(result.SmallestTransportCorrection, 1.0 - 1e-3);
  EXPECT_LT(result.LargestTransportCorrection, 1.0 + 1e-3);
}

TEST(TransportBalance, TheBackwardPassReportsItsProgressAndStopsWhenAsked)
{
  const Medium medium = ToMedium(SceneLibrary::Make("haze-block", 16));
  const CubeTables tables(8, medium.GetSpacing(), medium.GetExtent());
  const CellModel cell(tables);
  std::vector<double> fractions;
  TransportBalance reported;
  ASSERT_TRUE(BalanceTransport(
    medium, tables, cell,
    [&](double fraction)
    {
      fractions.push_back(fraction);
      return true;
    },
    reported));
  ASSERT_GE(fractions.size(), 4u);
  for (std::size_t n = 1; n < fractions.size(); ++n)
  {
    EXPECT_GT(fractions[n], fractions[n - 1]);
  }
  EXPECT_EQ(fractions.back(), 1.0);
  // In batches or in one, the same sums.
  const TransportBalance whole = BalanceTransport(medium, tables, cell);
  EXPECT_EQ(reported.Correction, whole.Correction);
  EXPECT_EQ(reported.Coupling, whole.Coupling);
  EXPECT_EQ(reported.Escape, whole.Escape);

  std::size_t calls = 0;
  TransportBalance aborted;
  EXPECT_FALSE(BalanceTransport(
    medium, tables, cell,
    [&](double fraction)
    {
      EXPECT_LT(fraction, 1.0);
      return ++calls < 2;
    },
    aborted));
  EXPECT_EQ(calls, 2u);
}

TEST(TransportBalance, TheGatherWorkIsLessWhereOpaqueVoxelsEndTheRays)
{
  // A divided sweep shares its receivers by the work of their gathers: a receiver beside an
  // opaque half of the grid walks fewer steps than the same receiver in haze everywhere, every
  // receiver walks at least its rays, and an empty voxel (which the backward pass skips) counts
  // as the mean of the others.
  Medium haze({ 8, 8, 8 }, { 1.0, 1.0, 1.0 }, 1);
  std::fill(haze.Extinction.begin(), haze.Extinction.end(), 0.1f);
  Medium half = haze;
  for (int k = 0; k < 8; ++k)
  {
    for (int j = 0; j < 8; ++j)
    {
      for (int i = 4; i < 8; ++i)
      {
        half.Extinction[half.Index(i, j, k)] = INFINITY;
      }
    }
  }
  half.Extinction[half.Index(0, 0, 0)] = 0.0f;
  const CubeTables tables(4, haze.GetSpacing(), haze.GetExtent());
  const CellModel cell(tables);
  const TransportBalance open = BalanceTransport(haze, tables, cell);
  const TransportBalance shaded = BalanceTransport(half, tables, cell);
  ASSERT_EQ(open.GatherWork.size(), haze.GetNumberOfVoxels());
  const std::size_t receiver = haze.Index(3, 4, 4);
  EXPECT_LT(shaded.GatherWork[receiver], 0.8f * open.GatherWork[receiver]);
  double total = 0.0;
  for (std::size_t v = 0; v < half.GetNumberOfVoxels(); ++v)
  {
    EXPECT_GE(open.GatherWork[v], tables.GetNumberOfPixels()) << "voxel " << v;
    total += v == half.Index(0, 0, 0) ? 0.0 : shaded.GatherWork[v];
  }
  EXPECT_NEAR(shaded.GatherWork[half.Index(0, 0, 0)], total / (half.GetNumberOfVoxels() - 1),
    1e-3 * total / half.GetNumberOfVoxels());
}
