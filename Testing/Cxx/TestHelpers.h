// SPDX-License-Identifier: BSD-3-Clause
// Helpers of the tests that run on either backend: the backend chosen by the environment.
#ifndef globalcube_TestHelpers_h
#define globalcube_TestHelpers_h

#include "CoreTestHelpers.h"
#include "vtkGlobalCubeSweepBackend.h"

#include <vtkSmartPointer.h>

namespace globalcube
{
namespace test
{

/**
 * The backend the solver tests run on: the CPU, or, with GLOBALCUBE_TEST_BACKEND=opengl in the
 * environment (ctest runs the physics tests both ways), the registered accelerated backend (the
 * OpenGL one) on the headless software renderer.
 */
inline SweepOperatorFactory TestBackend()
{
  const char* name = std::getenv("GLOBALCUBE_TEST_BACKEND");
  if (!name || std::string(name) != "opengl")
  {
    return SweepOperatorFactory();
  }
  static vtkSmartPointer<vtkGlobalCubeSweepBackend> backend;
  if (!backend)
  {
    backend.TakeReference(vtkGlobalCubeSweepBackend::New());
    if (!backend)
    {
      ADD_FAILURE() << "no accelerated backend is registered (GlobalCube::BackendOpenGL)";
      return SweepOperatorFactory();
    }
    backend->SetDevice(vtkGlobalCubeSweepBackend::SOFTWARE); // the same on every machine
  }
  return backend->GetSweepFactory();
}

/// The flat solve of @p medium on TestBackend().
inline SolverResult SolveOnTestBackend(
  const Medium& medium, int frameBufferSize, double tolerance = 1e-5)
{
  const SolverResult result = Solve(medium, frameBufferSize, tolerance, TestBackend());
  if (TestBackend())
  {
    EXPECT_EQ(result.Device.rfind("OpenGL", 0), 0u) << result.Device;
  }
  return result;
}

} // namespace test
} // namespace globalcube

#endif
