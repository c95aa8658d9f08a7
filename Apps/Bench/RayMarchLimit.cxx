// SPDX-License-Identifier: BSD-3-Clause
#include "RayMarchLimit.h"

#include "vtkGlobalCubeOffscreenWindow.h"
#include "vtkGlobalCubeRayMarchFS.h"

#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace globalcube
{
namespace bench
{

double MeasureRayMarchLimit(int device, int size, int steps)
{
  constexpr int target = 1024;
  std::string error;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> window;
  window.TakeReference(vtkGlobalCubeOffscreenWindow::NewHeadless(device, 1, 1, &error));
  if (!window)
  {
    throw std::runtime_error("no headless OpenGL context for the ray-march limit: " + error);
  }
  window->MakeCurrent();
  std::vector<float> extinction(static_cast<std::size_t>(size) * size * size);
  for (std::size_t n = 0; n < extinction.size(); ++n)
  {
    extinction[n] = 0.001f * static_cast<float>(n % 97);
  }
  // Float textures (single-channel volume, RGBA target); the shader reads texels, no filtering.
  vtkNew<vtkTextureObject> volume;
  volume->SetContext(window);
  volume->Create3DFromRaw(size, size, size, 1, VTK_FLOAT, extinction.data());
  vtkNew<vtkTextureObject> output;
  output->SetContext(window);
  output->Allocate2D(target, target, 4, VTK_FLOAT);
  vtkOpenGLQuadHelper quad(window, nullptr, vtkGlobalCubeRayMarchFS, "");
  if (!quad.Program || !quad.Program->GetCompiled())
  {
    throw std::runtime_error("the ray-march shader does not compile on this context: " +
      std::string(quad.Program ? quad.Program->GetError() : "no program"));
  }

  vtkOpenGLState* state = window->GetState();
  const vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  const vtkOpenGLState::ScopedglViewport viewport(state);
  state->vtkglDisable(GL_BLEND);
  state->PushFramebufferBindings();
  vtkNew<vtkOpenGLFramebufferObject> framebuffer;
  framebuffer->SetContext(window);
  framebuffer->Bind();
  framebuffer->AddColorAttachment(0, output);
  framebuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, target, target);
  const auto march = [&]()
  {
    window->GetShaderCache()->ReadyShaderProgram(quad.Program);
    quad.Program->SetUniformi("steps", steps);
    quad.Program->SetUniformi("size", size);
    volume->Activate();
    quad.Program->SetUniformi("volumeTexture", volume->GetTextureUnit());
    quad.Render();
    volume->Deactivate();
    glFinish();
  };
  march(); // compiles and warms up
  const auto start = std::chrono::steady_clock::now();
  march();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state->PopFramebufferBindings();
  return static_cast<double>(target) * target * steps / seconds;
}

} // namespace bench
} // namespace globalcube
