// SPDX-License-Identifier: BSD-3-Clause
// The headless EGL window: it makes a context without an X server and renders a VTK scene.
#include "vtkGlobalCubeOffscreenWindow.h"

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

TEST(OffscreenWindow, RendersWithoutDisplay)
{
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr) << "run this test headless (DISPLAY unset)";
  std::string error;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> window;
  window.TakeReference(vtkGlobalCubeOffscreenWindow::NewHeadless(
    vtkGlobalCubeOffscreenWindow::SOFTWARE, 120, 100, &error));
  ASSERT_NE(window, nullptr) << error;
  EXPECT_NE(std::string(window->GetRendererDescription()).find("llvmpipe"), std::string::npos)
    << window->GetRendererDescription();
  EXPECT_FALSE(window->GetIsHardware());

  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty();
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.0, 0.0, 0.0);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dimensions[3];
  image->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[0], 120);
  EXPECT_EQ(dimensions[1], 100);
  vtkUnsignedCharArray* pixels =
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  ASSERT_NE(pixels, nullptr);
  // The centre shows the lit sphere, the corner the black background.
  const int centre = (50 * 120 + 60) * pixels->GetNumberOfComponents();
  EXPECT_GT(pixels->GetValue(centre), 50);
  EXPECT_EQ(pixels->GetValue(0), 0);
}

TEST(OffscreenWindow, GpuRequestWithoutGpuFailsClearly)
{
  std::string error;
  vtkGlobalCubeOffscreenWindow* window =
    vtkGlobalCubeOffscreenWindow::NewHeadless(vtkGlobalCubeOffscreenWindow::GPU, 10, 10, &error);
  if (window)
  {
    EXPECT_TRUE(window->GetIsHardware());
    window->Delete();
    GTEST_SKIP() << "this machine has a GPU";
  }
  EXPECT_NE(error.find("GPU"), std::string::npos) << error;
}
