// SPDX-License-Identifier: BSD-3-Clause
// The OpenGL backend against the CPU backend: the same discretisation, so the same answer to
// float round-off (the largest relative difference of G within 1e-4 over the voxels with G above
// 1e-3 of its maximum), headless on the software renderer.
#include "CoreTestHelpers.h"

#include "vtkGlobalCubeOpenGLSweepBackend.h"

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdlib>

using namespace globalcube;

namespace
{
/// Run the same 12 Jacobi sweeps of @p medium on both backends (a fixed count: where a
/// tolerance decides, round-off can stop one backend a sweep before the other) and return the
/// largest relative difference of G over the bright voxels; @p gatherLevels > 1: the multi-level
/// gather.
double CompareBackends(
  const Medium& medium, int frameBufferSize, SolverResult& gpu, int gatherLevels = 1)
{
  SolverSettings settings;
  settings.FrameBufferSize = frameBufferSize;
  settings.GatherLevels = gatherLevels;
  settings.ConvergenceTolerance = 1e-30;
  settings.MaximumIterations = 12;
  settings.Acceleration = SolverSettings::AccelerationType::Jacobi;
  SolverResult cpu;
  EXPECT_TRUE(FlatSolver(medium, settings).Solve(cpu));
  vtkNew<vtkGlobalCubeOpenGLSweepBackend> projector;
  projector->SetDevice(1); // software: the same everywhere
  const std::string unsupported =
    projector->CheckSupport(medium.GetExtent(), medium.GetNumberOfChannels(), frameBufferSize);
  EXPECT_EQ(unsupported, "");
  EXPECT_TRUE(FlatSolver(medium, settings)
                .Solve(gpu, FlatSolver::ProgressCallback(),
                  [&](const SweepContext& context) { return projector->CreateSweep(context); }));
  EXPECT_NE(gpu.Device.find("OpenGL"), std::string::npos) << gpu.Device;
  EXPECT_EQ(cpu.Iterations, gpu.Iterations);
  const std::vector<float>& a = cpu.IncidentRadiation;
  const std::vector<float>& b = gpu.IncidentRadiation;
  EXPECT_EQ(a.size(), b.size());
  const float largest = *std::max_element(a.begin(), a.end());
  double worst = 0.0;
  for (std::size_t n = 0; n < a.size() && n < b.size(); ++n)
  {
    EXPECT_TRUE(std::isfinite(b[n]));
    if (a[n] > 1e-3f * largest)
    {
      worst = std::max(worst, std::fabs(static_cast<double>(b[n]) - a[n]) / a[n]);
    }
  }
  for (int c = 0; c < medium.GetNumberOfChannels(); ++c)
  {
    EXPECT_NEAR(gpu.EmittedPower[c], cpu.EmittedPower[c], 1e-5 * cpu.EmittedPower[c]);
    EXPECT_NEAR(gpu.EscapedPower[c], cpu.EscapedPower[c], 1e-4 * cpu.EmittedPower[c]);
  }
  return worst;
}

void ExpectAgreement(const Medium& medium, const char* name, int gatherLevels = 1)
{
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr) << "run this test headless (DISPLAY unset)";
  for (int r : { 8, 16 })
  {
    SolverResult gpu;
    const double worst = CompareBackends(medium, r, gpu, gatherLevels);
    std::printf("%s R=%d, %d gather level(s): max relative difference of G %.2e\n", name, r,
      gatherLevels, worst);
    EXPECT_LT(worst, 1e-4) << name << ", R = " << r;
  }
}

/// A coloured scene with anisotropic scattering: haze-block with g = 0.6 in the haze, each
/// channel with its own albedo and emission.
Medium ColouredAnisotropic()
{
  const Medium gray = ToMedium(SceneLibrary::Make("haze-block", 8, { { "g", 0.6 } }));
  Medium colour(gray.GetExtent(), gray.GetSpacing(), 3);
  const double albedoScale[3] = { 1.0, 0.7, 0.3 };
  const double emissionScale[3] = { 1.0, 0.5, 2.0 };
  for (std::size_t n = 0; n < gray.GetNumberOfVoxels(); ++n)
  {
    for (int c = 0; c < 3; ++c)
    {
      colour.Extinction[3 * n + c] = gray.Extinction[n];
      colour.Albedo[3 * n + c] = static_cast<float>(gray.Albedo[n] * albedoScale[c]);
      colour.Emission[3 * n + c] = static_cast<float>(gray.Emission[n] * emissionScale[c]);
      colour.Anisotropy[3 * n + c] = gray.Anisotropy[n];
    }
  }
  return colour;
}
} // namespace

TEST(OpenGLBackend, HazeBlockMatchesCpu)
{
  ExpectAgreement(ToMedium(SceneLibrary::Make("haze-block", 8)), "haze-block 8^3");
}

TEST(OpenGLBackend, WallMatchesCpu)
{
  ExpectAgreement(ToMedium(SceneLibrary::Make("wall", 8)), "wall 8^3");
}

TEST(OpenGLBackend, ColouredAnisotropicMatchesCpu)
{
  const Medium medium = ColouredAnisotropic();
  ASSERT_NE(*std::max_element(medium.Anisotropy.begin(), medium.Anisotropy.end()), 0.0f);
  ExpectAgreement(medium, "coloured anisotropic 8^3");
}

// The multi-level gather (two coarse levels at 8^3; OpenGLSweep.MultiLevelGather checks more
// levels sweep by sweep): the whole solver, its transport balance on the multi-level rays.
TEST(OpenGLBackend, MultiLevelGatherMatchesCpu)
{
  ExpectAgreement(ColouredAnisotropic(), "coloured anisotropic 8^3", 3);
}

TEST(OpenGLBackend, IsTheSweepBackendOfVTKsObjectFactory)
{
  // The module's autoinit registers the override: the filters find it without naming it.
  vtkSmartPointer<vtkGlobalCubeSweepBackend> backend =
    vtkSmartPointer<vtkGlobalCubeSweepBackend>::Take(vtkGlobalCubeSweepBackend::New());
  ASSERT_NE(backend, nullptr);
  EXPECT_TRUE(backend->IsA("vtkGlobalCubeOpenGLSweepBackend")) << backend->GetClassName();
}
