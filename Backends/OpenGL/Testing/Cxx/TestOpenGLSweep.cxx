// SPDX-License-Identifier: BSD-3-Clause
// One sweep of the OpenGL backend against one sweep of the CPU backend from the same faces: every
// output of every voxel agrees to float round-off.
#include "CellModel.h"
#include "CpuSweep.h"
#include "CubeTables.h"
#include "GatherPyramid.h"
#include "PhaseTables.h"
#include "SceneLibrary.h"
#include "TransportBalance.h"
#include "vtkGlobalCubeOpenGLSweepBackend.h"

#include <vtkNew.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace globalcube;

namespace
{
void ExpectClose(
  const std::vector<float>& cpu, const std::vector<float>& gpu, const char* what, double relative)
{
  ASSERT_EQ(cpu.size(), gpu.size()) << what;
  const float largest = *std::max_element(cpu.begin(), cpu.end());
  double worst = 0.0;
  std::size_t at = 0;
  for (std::size_t n = 0; n < cpu.size(); ++n)
  {
    ASSERT_TRUE(std::isfinite(gpu[n])) << what << " at " << n;
    const double scale = std::max(std::fabs(cpu[n]), 1e-3f * largest);
    const double difference = std::fabs(static_cast<double>(gpu[n]) - cpu[n]) / scale;
    if (difference > worst)
    {
      worst = difference;
      at = n;
    }
  }
  std::printf("%-22s worst relative difference %.2e at %zu (cpu %g, gpu %g)\n", what, worst, at,
    cpu[at], gpu[at]);
  EXPECT_LT(worst, relative) << what;
}

/// @p gatherLevels > 1: the multi-level gather (GatherPyramid.h) with the default footprint.
void CompareOneSweep(const Medium& medium, int resolution, int atlasMiB = 256, int gatherLevels = 1)
{
  const CubeTables tables(resolution, medium.GetSpacing(), medium.GetExtent());
  PhaseTables phase(tables);
  phase.Prepare(medium.Anisotropy);
  const CellModel cell(tables, &phase);
  GatherSchedule schedule;
  schedule.Levels = gatherLevels;
  const GatherPyramid pyramid(medium, resolution, schedule);
  const GatherPyramid* coarse = pyramid.GetNumberOfLevels() > 0 ? &pyramid : nullptr;
  const TransportBalance balance = BalanceTransport(medium, tables, cell, coarse);
  const SweepContext context = { medium, tables, phase, cell, balance, coarse };
  // A non-trivial face field: every face of every voxel different.
  std::vector<float> faces(medium.GetNumberOfVoxels() * FaceCount * medium.GetNumberOfChannels());
  for (std::size_t n = 0; n < faces.size(); ++n)
  {
    faces[n] = 0.5f + 0.5f * std::sin(0.37f * static_cast<float>(n));
  }
  vtkNew<vtkGlobalCubeOpenGLSweepBackend> projector;
  projector->SetDevice(1);
  projector->SetAtlasMemory(atlasMiB);
  ASSERT_EQ(
    projector->CheckSupport(medium.GetExtent(), medium.GetNumberOfChannels(), resolution), "");
  std::unique_ptr<SweepOperator> gpu = projector->CreateSweep(context);
  std::unique_ptr<SweepOperator> cpu = MakeCpuSweep(context);
  SweepOutputs a;
  SweepOutputs b;
  SweepTally ta;
  SweepTally tb;
  // Two sweeps: the second gathers the faces the first left on the device.
  for (SweepOperator* sweep : { cpu.get(), gpu.get() })
  {
    sweep->LoadFaces(faces);
    ASSERT_TRUE(sweep->Sweep({}, sweep == cpu.get() ? ta : tb));
    sweep->ChainFaces();
    ASSERT_TRUE(sweep->Sweep({}, sweep == cpu.get() ? ta : tb));
  }
  cpu->StoreOutputs(a);
  gpu->StoreOutputs(b);
  ExpectClose(a.Faces, b.Faces, "faces", 1e-5);
  ExpectClose(a.IncidentRadiation, b.IncidentRadiation, "incident radiation", 1e-5);
  ExpectClose(a.Radiosity, b.Radiosity, "radiosity", 1e-5);
  EXPECT_NEAR(tb.MaxUpdate, ta.MaxUpdate, 1e-5 * ta.MaxUpdate);
  EXPECT_EQ(tb.VoxelSteps, ta.VoxelSteps);
}
} // namespace

TEST(OpenGLSweep, HazeBlock)
{
  CompareOneSweep(ToMedium(SceneLibrary::Make("haze-block", 6)), 4);
}

// Batches that end inside a z slice (a small atlas): the reduction of a slice takes several draws.
TEST(OpenGLSweep, BatchesSplitSlices)
{
  CompareOneSweep(ToMedium(SceneLibrary::Make("haze-block", 12)), 4, 1);
}

// The multi-level gather: coarse cells of three levels beyond the near field, split cells at the
// block, the wall and the sofas walked down to their voxels, RGB; edges at which the rays of
// rational directions cross several planes at once (the voxels' centres, the cells' corners).
TEST(OpenGLSweep, MultiLevelGather)
{
  CompareOneSweep(ToMedium(SceneLibrary::Make("haze-block", 12)), 8, 256, 4);
  CompareOneSweep(ToMedium(SceneLibrary::Make("wall", 12)), 4, 256, 4);
  CompareOneSweep(ToMedium(SceneLibrary::Make("lounge", 8)), 4, 256, 4);
}

// R = 32: 6144 pixels per receiver. (llvmpipe stops an invocation after 65535 loop iterations
// in all; the reduction stays below that up to R = 73.)
TEST(OpenGLSweep, LargeFrameBuffer)
{
  CompareOneSweep(ToMedium(SceneLibrary::Make("isothermal-cube", 6)), 32);
}
