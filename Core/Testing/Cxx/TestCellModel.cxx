// SPDX-License-Identifier: BSD-3-Clause
// The per-face voxel model: its three required limits and its energy bookkeeping
// (docs/method.md §4).
#include "CellModel.h"
#include "HalfSpace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace globalcube;

namespace
{
struct Fixture
{
  Fixture()
    : Tables(8, { 1.0, 1.0, 1.0 }, { 4, 4, 4 })
    , Cell(Tables)
    , Incident(Tables.GetNumberOfPixels(), 0.0f)
  {
  }
  CellUpdate Update(double sigma, double albedo, double emission)
  {
    CellUpdate update;
    CellModel::Gather gather;
    gather.Radiance = this->Incident.data();
    this->Cell.Update({ sigma, albedo, emission }, gather, update);
    return update;
  }
  /// Light of radiance @p value arriving along every pixel whose direction has d[axis] * side > 0.
  void IlluminateFrom(int axis, int side, float value)
  {
    for (int k = 0; k < this->Tables.GetNumberOfPixels(); ++k)
    {
      this->Incident[k] = this->Tables.GetPixel(k).Direction[axis] * side > 0 ? value : 0.0f;
    }
  }
  CubeTables Tables;
  CellModel Cell;
  std::vector<float> Incident;
};
} // namespace

TEST(CellModel, ThinVoxelIsIsotropicWithSourceEPlusAlbedoTimesGOverFourPi)
{
  Fixture f;
  f.IlluminateFrom(0, 1, 2.0f);
  double G = 0.0;
  for (int k = 0; k < f.Tables.GetNumberOfPixels(); ++k)
  {
    G += f.Incident[k] * f.Tables.GetPixel(k).SolidAngle;
  }
  const CellUpdate u = f.Update(1e-9, 0.7, 0.25);
  for (int face = 0; face < FaceCount; ++face)
  {
    EXPECT_NEAR(u.Faces[face], 0.25 + 0.7 * G / (4.0 * M_PI), 1e-6);
  }
  EXPECT_NEAR(u.IncidentRadiation, G, 1e-6 * G);
}

TEST(CellModel, OpaqueVoxelFaceSeesOnlyLightFromOutsideThatFace)
{
  Fixture f;
  f.IlluminateFrom(0, 1, 3.0f); // light arriving from +x
  const CellUpdate lit = f.Update(INFINITY, 0.8, 0.0);
  EXPECT_GT(lit.Faces[1], 0.0); // the +x face is lit
  EXPECT_EQ(lit.Faces[0], 0.0); // the -x face stays exactly dark
  const CellUpdate emitting = f.Update(INFINITY, 0.0, 0.5);
  EXPECT_NEAR(emitting.Faces[0], 0.5, 1e-12); // an opaque black voxel shows its Source
  // Doubling the light on +x doubles the +x face and changes nothing else.
  f.IlluminateFrom(0, 1, 6.0f);
  const CellUpdate brighter = f.Update(INFINITY, 0.8, 0.0);
  EXPECT_NEAR(brighter.Faces[1], 2.0 * lit.Faces[1], 1e-9);
  for (int face : { 0, 2, 3, 4, 5 })
  {
    EXPECT_NEAR(brighter.Faces[face], 2.0 * lit.Faces[face], 1e-9);
  }
}

TEST(CellModel, PowerIsConservedAndNeverCreated)
{
  Fixture f;
  const double sigmas[] = { 0.0, 1e-3, 0.1, 1.0, 10.0, 1e4, INFINITY };
  for (double sigma : sigmas)
  {
    for (double albedo : { 0.0, 0.5, 0.99, 1.0 })
    {
      const double emission = std::isinf(sigma) && albedo == 1.0 ? 0.0 : 0.3;
      f.IlluminateFrom(1, -1, 1.5f);
      const CellUpdate u = f.Update(sigma, albedo, emission);
      // What is born or collides either leaves or is absorbed.
      EXPECT_NEAR(u.EmittedPower + u.CollidedPower, u.LeavingPower + u.AbsorbedPower,
        1e-9 * (u.EmittedPower + u.CollidedPower + 1e-30));
      EXPECT_GE(u.AbsorbedPower, -1e-9 * (u.EmittedPower + u.CollidedPower))
        << "sigma " << sigma << " albedo " << albedo;
      if (albedo == 1.0 && emission == 0.0)
      {
        EXPECT_NEAR(u.AbsorbedPower, 0.0, 1e-9 * u.CollidedPower); // conservative: nothing absorbed
      }
      if (albedo == 0.0)
      {
        // Without scattering every face shows the Source and nothing collided comes back out.
        for (double value : u.Faces)
        {
          EXPECT_NEAR(value, emission, 1e-12);
        }
      }
      for (double value : u.Faces)
      {
        EXPECT_TRUE(std::isfinite(value));
        EXPECT_GE(value, 0.0);
      }
    }
  }
}

TEST(CellModel, UniformFieldIsReproducedAtEveryThickness)
{
  // Bathed in radiance e / (1 - a) from all sides, a voxel with Source e must show e / (1 - a):
  // the infinite-medium solution is a fixed point of the update.
  Fixture f;
  for (double sigma : { 1e-4, 0.3, 3.0, 100.0 })
  {
    for (double albedo : { 0.2, 0.9, 0.999 })
    {
      const double e = 0.1;
      const double S = e / (1.0 - albedo);
      std::fill(f.Incident.begin(), f.Incident.end(), static_cast<float>(S));
      const CellUpdate u = f.Update(sigma, albedo, e);
      for (double value : u.Faces)
      {
        EXPECT_NEAR(value, S, 2e-6 * S) << "sigma " << sigma << " albedo " << albedo;
      }
      EXPECT_NEAR(u.IncidentRadiation, 4.0 * M_PI * S, 1e-5 * 4.0 * M_PI * S);
    }
  }
}

TEST(CellModel, EscapeProbabilityGoesFromOneToZero)
{
  Fixture f;
  EXPECT_NEAR(f.Cell.UniformEscapeProbability(0.0), 1.0, 1e-12);
  EXPECT_EQ(f.Cell.UniformEscapeProbability(INFINITY), 0.0);
  double previous = 1.0;
  for (double sigma : { 0.01, 0.1, 1.0, 10.0, 100.0 })
  {
    const double p = f.Cell.UniformEscapeProbability(sigma);
    EXPECT_LT(p, previous);
    previous = p;
  }
  // Thick limit: P_u -> (surface area / 4) / (sigma V) = 1.5 / sigma for a unit cube (Cauchy).
  EXPECT_NEAR(f.Cell.UniformEscapeProbability(1e4) * 1e4, 1.5, 0.01);
}

TEST(CellModel, OpaqueVoxelReflectsDiffuseLightAsTheIsotropicHalfSpace)
{
  // Diffuse light on the +x face of an opaque voxel: the face leaves with the half-space's
  // spherical albedo of what arrives, and its Source leaves with the emissivity 1 - A that
  // Kirchhoff's law gives a half-space of S = e / (1 - a).
  Fixture f;
  f.IlluminateFrom(0, 1, 1.0f);
  for (double albedo : { 0.05, 0.4, 0.6, 0.8, 0.95, 0.999 })
  {
    const double reflected = HalfSpace::SphericalAlbedo(albedo);
    const CellUpdate lit = f.Update(INFINITY, albedo, 0.0);
    EXPECT_NEAR(lit.Faces[1], reflected, 1e-4 * reflected) << "albedo " << albedo;
    EXPECT_NEAR(lit.Faces[0], 0.0, 0.0) << "albedo " << albedo;
  }
  std::fill(f.Incident.begin(), f.Incident.end(), 0.0f);
  const double emissivity = 1.0 - HalfSpace::SphericalAlbedo(0.6);
  EXPECT_NEAR(f.Update(INFINITY, 0.6, 0.4).Faces[1], emissivity * 0.4 / 0.4, 1e-4);
}

TEST(CellModel, AnisotropicScatteringSendsLightForwardAndConservesPower)
{
  Fixture f;
  const std::vector<float> g = { 0.8f, -0.5f };
  PhaseTables phase(f.Tables);
  phase.Prepare(g);
  const CellModel anisotropic(f.Tables, &phase);
  f.IlluminateFrom(0, 1, 1.0f); // light arriving from +x travels towards -x
  CellModel::Gather gather;
  gather.Radiance = f.Incident.data();
  for (double sigma : { 1e-6, 0.5, 20.0 })
  {
    CellUpdate isotropic, forward, backward;
    f.Cell.Update({ sigma, 0.9, 0.0, 0.0 }, gather, isotropic);
    anisotropic.Update({ sigma, 0.9, 0.0, 0.8 }, gather, forward);
    anisotropic.Update({ sigma, 0.9, 0.0, -0.5 }, gather, backward);
    // Forward scattering (g > 0) carries the light on through the -x face, back scattering
    // (g < 0) returns it through +x.
    EXPECT_GT(forward.Faces[0], isotropic.Faces[0]) << sigma;
    EXPECT_LT(forward.Faces[1], isotropic.Faces[1]) << sigma;
    EXPECT_LT(backward.Faces[0], isotropic.Faces[0]) << sigma;
    EXPECT_GT(backward.Faces[1], isotropic.Faces[1]) << sigma;
    for (const CellUpdate* u : { &forward, &backward })
    {
      // The phase function moves light between faces; the power that leaves is unchanged.
      EXPECT_NEAR(u->LeavingPower, isotropic.LeavingPower, 1e-9 * isotropic.LeavingPower);
      EXPECT_NEAR(u->AbsorbedPower, isotropic.AbsorbedPower, 1e-9 * isotropic.CollidedPower);
    }
  }
  // Thin voxel, single scattering: the face weights average 4 pi p over each face's directions.
  EXPECT_NEAR(PhaseTables::HenyeyGreenstein(0.0, 0.3), 1.0 / (4.0 * M_PI), 1e-15);
  const auto weights = phase.Lookup(0.8, 0);
  double mean = 0.0;
  for (double w : weights)
  {
    mean += w / 6.0;
  }
  EXPECT_NEAR(mean, 1.0, 0.05); // a cube's faces share the sphere equally
}
