// SPDX-License-Identifier: BSD-3-Clause
// Degenerate grids and extreme scales: no NaN, no energy created, the answers the
// physics says they must be, and the pipeline re-executes exactly when a property changes.
#include "TestHelpers.h"

#include "vtkGlobalCubeRadiosity.h"
#include "vtkGlobalCubeScene.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace globalcube;

namespace
{
/// A medium of @p extent voxels of edge @p h: haze of optical thickness 0.3 per voxel, albedo 0.6,
/// and one emitting voxel.
Medium Haze(const std::array<int, 3>& extent, const std::array<double, 3>& h, double emission)
{
  Medium medium(extent, h, 1);
  const double size = (h[0] + h[1] + h[2]) / 3.0;
  std::fill(medium.Extinction.begin(), medium.Extinction.end(), static_cast<float>(0.3 / size));
  std::fill(medium.Albedo.begin(), medium.Albedo.end(), 0.6f);
  medium.Emission[medium.GetNumberOfVoxels() / 2] = static_cast<float>(emission);
  return medium;
}

void ExpectSane(const SolverResult& result, const char* what)
{
  ASSERT_TRUE(result.Converged) << what;
  for (float g : result.IncidentRadiation)
  {
    ASSERT_TRUE(std::isfinite(g) && g >= 0.0f) << what;
  }
  // No energy created or lost.
  EXPECT_NEAR(result.AbsorbedPower[0] + result.EscapedPower[0], result.EmittedPower[0],
    1e-3 * result.EmittedPower[0])
    << what;
}
} // namespace

TEST(HardCases, DegenerateAndOddGridsSolve)
{
  const std::array<std::array<int, 3>, 6> extents = { { { 1, 1, 1 }, { 1, 9, 1 }, { 9, 1, 1 },
    { 9, 7, 1 }, { 17, 23, 31 }, { 2, 3, 5 } } };
  for (const auto& extent : extents)
  {
    const SolverResult result = test::SolveOnTestBackend(Haze(extent, { 1, 1, 1 }, 1.0), 4, 1e-6);
    ExpectSane(result, "grid");
  }
}

TEST(HardCases, ScaleInvarianceFromMicrometresToMegametres)
{
  // With opacity per voxel the optical geometry does not depend on the spacing: G must not either.
  const SolverResult unit = test::SolveOnTestBackend(Haze({ 8, 8, 8 }, { 1, 1, 1 }, 1.0), 4, 1e-6);
  for (double h : { 2.0, 0.5, 1e-6, 1e6 })
  {
    const SolverResult scaled = test::SolveOnTestBackend(Haze({ 8, 8, 8 }, { h, h, h }, 1.0), 4, 1e-6);
    ExpectSane(scaled, "scaled");
    for (std::size_t v = 0; v < unit.IncidentRadiation.size(); ++v)
    {
      EXPECT_NEAR(
        scaled.IncidentRadiation[v], unit.IncidentRadiation[v], 1e-4 * unit.IncidentRadiation[v])
        << "spacing " << h << " voxel " << v;
    }
  }
  // Anisotropic spacing (1, 1, 4) solves too.
  ExpectSane(test::SolveOnTestBackend(Haze({ 8, 8, 8 }, { 1, 1, 4 }, 1.0), 4, 1e-6), "anisotropic spacing");
}

TEST(HardCases, SourcesFromOneEMinusTwelveToOneETwelveKeepTheirRelativeAccuracy)
{
  // Linear transport: a scene with one faint and one bright source is the sum of the two scenes.
  const std::array<int, 3> extent = { 9, 9, 9 };
  Medium faint = Haze(extent, { 1, 1, 1 }, 0.0);
  Medium bright = faint;
  Medium both = faint;
  faint.Emission[0] = 1e-12f;
  bright.Emission[faint.GetNumberOfVoxels() - 1] = 1e12f;
  both.Emission[0] = 1e-12f;
  both.Emission[faint.GetNumberOfVoxels() - 1] = 1e12f;
  const SolverResult a = test::SolveOnTestBackend(faint, 4, 1e-6);
  const SolverResult b = test::SolveOnTestBackend(bright, 4, 1e-6);
  const SolverResult ab = test::SolveOnTestBackend(both, 4, 1e-6);
  ExpectSane(ab, "1e-12 .. 1e12");
  for (std::size_t v = 0; v < ab.Faces.size(); ++v)
  {
    const double sum = static_cast<double>(a.Faces[v]) + b.Faces[v];
    EXPECT_NEAR(ab.Faces[v], sum, 1e-4 * sum) << v;
  }
  // The two sources sit in opposite corners of a homogeneous cube: the faint run is the bright
  // run mirrored through the centre and scaled by 1e-24, to single-precision round-off. (Face 4,
  // -z, of the first voxel mirrors face 5, +z, of the last.)
  EXPECT_GT(a.Faces[4], 0.0f);
  EXPECT_NEAR(a.Faces[4] * 1e24, b.Faces.back(), 1e-4 * b.Faces.back());
}

TEST(HardCases, AnisotropyCloseToOneStaysFinite)
{
  // Henyey-Greenstein g up to 0.999 (the tables at +-0.95 and +-0.99 bracket it; a table at 1
  // would be a delta: NaN).
  for (float g : { 0.97f, -0.99f, 0.999f })
  {
    Medium medium = Haze({ 6, 6, 6 }, { 1, 1, 1 }, 1.0);
    std::fill(medium.Anisotropy.begin(), medium.Anisotropy.end(), g);
    const SolverResult result = test::SolveOnTestBackend(medium, 4, 1e-6);
    ExpectSane(result, "g close to 1");
  }
}

TEST(HardCases, ClosedOpaqueRoomLetsNothingEscape)
{
  // A light in haze inside a one-voxel opaque shell: everything emitted is absorbed inside.
  const std::array<int, 3> extent = { 10, 10, 10 };
  Medium room = Haze(extent, { 1, 1, 1 }, 0.0);
  for (int k = 0; k < extent[2]; ++k)
  {
    for (int j = 0; j < extent[1]; ++j)
    {
      for (int i = 0; i < extent[0]; ++i)
      {
        const bool shell = i == 0 || j == 0 || k == 0 || i == extent[0] - 1 || j == extent[1] - 1 ||
          k == extent[2] - 1;
        if (shell)
        {
          room.Extinction[room.Index(i, j, k)] = INFINITY;
          room.Albedo[room.Index(i, j, k)] = 0.5f;
        }
      }
    }
  }
  room.Emission[room.Index(5, 5, 5)] = 1.0f;
  const SolverResult result = test::SolveOnTestBackend(room, 4, 1e-6);
  ExpectSane(result, "closed room");
  EXPECT_EQ(result.EscapedPower[0], 0.0);
  // Everything emitted is absorbed in the room.
  EXPECT_NEAR(result.AbsorbedPower[0], result.EmittedPower[0], 1e-3 * result.EmittedPower[0]);
  std::printf("closed room: absorbed / emitted = %.5f, escaped %g\n",
    result.AbsorbedPower[0] / result.EmittedPower[0], result.EscapedPower[0]);
}

TEST(HardCases, PropertyChangeReExecutesAndNoChangeDoesNot)
{
  vtkNew<vtkGlobalCubeScene> scene;
  scene->SetSceneName("haze-block");
  scene->SetSize(6);
  vtkNew<vtkGlobalCubeRadiosity> filter;
  filter->SetInputConnection(scene->GetOutputPort());
  filter->SetFrameBufferSize(4);
  int runs = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&runs);
  counter->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  filter->AddObserver(vtkCommand::StartEvent, counter);
  filter->Update();
  EXPECT_EQ(runs, 1);
  filter->Update();
  filter->SetFrameBufferSize(4); // the same value: not a change
  filter->Update();
  EXPECT_EQ(runs, 1);
  const double before =
    filter->GetOutput()->GetPointData()->GetArray("IncidentRadiation")->GetRange()[1];
  filter->SetFrameBufferSize(6);
  filter->Update();
  EXPECT_EQ(runs, 2);
  const double after =
    filter->GetOutput()->GetPointData()->GetArray("IncidentRadiation")->GetRange()[1];
  EXPECT_NE(before, after);
  filter->Update();
  EXPECT_EQ(runs, 2);
  // Twice the same run: identical output.
  vtkNew<vtkGlobalCubeRadiosity> again;
  again->SetInputConnection(scene->GetOutputPort());
  again->SetFrameBufferSize(6);
  again->Update();
  vtkDataArray* first = filter->GetOutput()->GetPointData()->GetArray("RadiosityFaces");
  vtkDataArray* second = again->GetOutput()->GetPointData()->GetArray("RadiosityFaces");
  for (vtkIdType t = 0; t < first->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < 6; ++c)
    {
      ASSERT_EQ(first->GetComponent(t, c), second->GetComponent(t, c));
    }
  }
}
