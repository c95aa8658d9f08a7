// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeOffscreenWindow.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLState.h"
#include "vtk_glew.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkGlobalCubeOffscreenWindow);

struct vtkGlobalCubeOffscreenWindow::EglState
{
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext Context = EGL_NO_CONTEXT;
  EGLSurface Surface = EGL_NO_SURFACE; ///< a 1x1 pbuffer where surfaceless contexts are refused
};

namespace
{
bool HasExtension(const char* list, const char* name)
{
  if (!list)
  {
    return false;
  }
  const std::size_t length = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
  {
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0'))
    {
      return true;
    }
  }
  return false;
}

/// The first EGL device that is not Mesa's software device, or EGL_NO_DEVICE_EXT.
EGLDeviceEXT FindHardwareDevice(std::string& why)
{
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!HasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
    !HasExtension(clientExtensions, "EGL_EXT_platform_device"))
  {
    why = "EGL offers no device enumeration (EGL_EXT_device_enumeration, EGL_EXT_platform_device)";
    return EGL_NO_DEVICE_EXT;
  }
  auto queryDevices =
    reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString =
    reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  EGLint count = 0;
  if (!queryDevices || !queryDeviceString || !queryDevices(0, nullptr, &count) || count <= 0)
  {
    why = "EGL lists no devices";
    return EGL_NO_DEVICE_EXT;
  }
  std::vector<EGLDeviceEXT> devices(count);
  queryDevices(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices)
  {
    if (!HasExtension(queryDeviceString(device, EGL_EXTENSIONS), "EGL_MESA_device_software"))
    {
      return device;
    }
  }
  why = "EGL lists only Mesa's software device: no GPU";
  return EGL_NO_DEVICE_EXT;
}
} // namespace

vtkGlobalCubeOffscreenWindow::vtkGlobalCubeOffscreenWindow()
  : Egl(new EglState)
{
  this->SetOffScreenRendering(1);
  // There is no window-system framebuffer to show anything in: VTK renders into its own
  // framebuffer objects, and images are read from there.
  this->SetFrameBlitModeToNoBlit();
  this->SetOwnContext(1);
  this->SetWindowName("globalcube offscreen");
}

vtkGlobalCubeOffscreenWindow::~vtkGlobalCubeOffscreenWindow()
{
  this->Finalize();
  delete this->Egl;
}

void vtkGlobalCubeOffscreenWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Device: "
     << (this->Device == SOFTWARE ? "Software" : (this->Device == GPU ? "GPU" : "Auto")) << "\n";
  os << indent << "IsHardware: " << this->IsHardware << "\n";
  os << indent << "RendererDescription: " << this->RendererDescription << "\n";
  os << indent << "ContextError: " << this->ContextError << "\n";
}

bool vtkGlobalCubeOffscreenWindow::CreateContext()
{
  EglState& egl = *this->Egl;
  this->ContextError.clear();
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
    eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay)
  {
    this->ContextError = "EGL has no eglGetPlatformDisplayEXT (is libegl1 installed?)";
    return false;
  }

  std::string noGpu;
  if (this->Device != SOFTWARE)
  {
    EGLDeviceEXT device = FindHardwareDevice(noGpu);
    if (device != EGL_NO_DEVICE_EXT)
    {
      egl.Display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      this->IsHardware = egl.Display != EGL_NO_DISPLAY;
    }
    if (egl.Display == EGL_NO_DISPLAY && this->Device == GPU)
    {
      this->ContextError =
        "no GPU context: " + (noGpu.empty() ? "the EGL device platform refused the device" : noGpu);
      return false;
    }
  }
  if (egl.Display == EGL_NO_DISPLAY)
  {
    if (!HasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
    {
      this->ContextError =
        "EGL lacks Mesa's surfaceless platform (install libegl1 and libgl1-mesa-dri)";
      return false;
    }
    egl.Display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    this->IsHardware = false;
  }
  EGLint major = 0;
  EGLint minor = 0;
  if (egl.Display == EGL_NO_DISPLAY || !eglInitialize(egl.Display, &major, &minor))
  {
    this->ContextError = "eglInitialize failed on the headless display";
    egl.Display = EGL_NO_DISPLAY;
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API))
  {
    this->ContextError = "this EGL has no desktop OpenGL (eglBindAPI(EGL_OPENGL_API) failed)";
    return false;
  }
  const EGLint configAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
    EGL_DEPTH_SIZE, 24, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(egl.Display, configAttributes, &config, 1, &configs) || configs < 1)
  {
    this->ContextError = "EGL offers no RGBA8 + depth24 OpenGL configuration";
    return false;
  }
  // VTK's OpenGL2 backend needs a 3.2 core profile.
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  egl.Context = eglCreateContext(egl.Display, config, EGL_NO_CONTEXT, contextAttributes);
  if (egl.Context == EGL_NO_CONTEXT)
  {
    this->ContextError = "EGL refused an OpenGL 3.2 core context";
    return false;
  }
  if (!eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl.Context))
  {
    const EGLint pbufferAttributes[] = { EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE };
    egl.Surface = eglCreatePbufferSurface(egl.Display, config, pbufferAttributes);
    if (egl.Surface == EGL_NO_SURFACE ||
      !eglMakeCurrent(egl.Display, egl.Surface, egl.Surface, egl.Context))
    {
      this->ContextError = "eglMakeCurrent failed on the headless context";
      return false;
    }
  }
  return true;
}

void vtkGlobalCubeOffscreenWindow::DestroyContext()
{
  EglState& egl = *this->Egl;
  if (egl.Display != EGL_NO_DISPLAY)
  {
    if (eglGetCurrentContext() == egl.Context)
    {
      eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (egl.Surface != EGL_NO_SURFACE)
    {
      eglDestroySurface(egl.Display, egl.Surface);
    }
    if (egl.Context != EGL_NO_CONTEXT)
    {
      eglDestroyContext(egl.Display, egl.Context);
    }
    // No eglTerminate: the platform display is shared by every context of the process.
  }
  egl = EglState();
  this->SetReadyForRendering(false);
  this->Initialized = false;
}

bool vtkGlobalCubeOffscreenWindow::InitializeContext()
{
  if (this->Egl->Context != EGL_NO_CONTEXT)
  {
    this->MakeCurrent();
    return true;
  }
  if (!this->CreateContext())
  {
    this->DestroyContext();
    return false;
  }
  this->OpenGLInit();
  if (!this->Initialized)
  {
    this->ContextError = "OpenGL on the headless context is older than 3.2 or GLEW failed";
    this->DestroyContext();
    return false;
  }
  std::ostringstream description;
  const auto text = [](GLenum name)
  {
    const GLubyte* value = glGetString(name);
    return value ? reinterpret_cast<const char*>(value) : "?";
  };
  description << text(GL_VENDOR) << " | " << text(GL_RENDERER) << " | " << text(GL_VERSION);
  this->RendererDescription = description.str();
  this->SetReadyForRendering(true);
  this->SetMapped(1);
  this->SetIsDirect(1);
  this->SetSupportsOpenGL(1);
  return true;
}

void vtkGlobalCubeOffscreenWindow::OpenGLInitContext()
{
  // vtkOpenGLRenderWindow::OpenGLInitContext() with one difference: glewInit() returns
  // GLEW_ERROR_NO_GLX_DISPLAY on an EGL context once it has loaded the OpenGL entry points
  // (only the GLX extension query fails), and that is accepted.
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  const GLenum result = glewInit();
  if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
  {
    vtkErrorMacro("GLEW could not be initialized: " << glewGetErrorString(result));
    return;
  }
  if (!GLEW_VERSION_3_2)
  {
    vtkErrorMacro("The headless OpenGL context is older than 3.2");
    return;
  }
  this->Initialized = true;
  GLfloat lineWidthRange[2] = { 1.0f, 1.0f };
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineWidthRange);
  this->MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? lineWidthRange[1] : 1.0f;
  this->GetState()->Initialize(this);
}

int vtkGlobalCubeOffscreenWindow::GetColorBufferSizes(int* rgba)
{
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = 8;
  }
  return 32;
}

void vtkGlobalCubeOffscreenWindow::MakeCurrent()
{
  const EglState& egl = *this->Egl;
  if (egl.Context != EGL_NO_CONTEXT && eglGetCurrentContext() != egl.Context)
  {
    eglMakeCurrent(egl.Display, egl.Surface, egl.Surface, egl.Context);
  }
}

void vtkGlobalCubeOffscreenWindow::ReleaseCurrent()
{
  const EglState& egl = *this->Egl;
  if (egl.Context != EGL_NO_CONTEXT && eglGetCurrentContext() == egl.Context)
  {
    eglMakeCurrent(egl.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

bool vtkGlobalCubeOffscreenWindow::IsCurrent()
{
  return this->Egl->Context != EGL_NO_CONTEXT && eglGetCurrentContext() == this->Egl->Context;
}

void vtkGlobalCubeOffscreenWindow::Frame()
{
  // Nothing to swap: the image stays in VTK's framebuffers, where ReadPixels finds it.
  this->vtkOpenGLRenderWindow::Frame();
}

void vtkGlobalCubeOffscreenWindow::Render()
{
  if (!this->InitializeContext())
  {
    vtkErrorMacro("Cannot render: " << this->ContextError);
    return;
  }
  this->Superclass::Render();
}

void vtkGlobalCubeOffscreenWindow::Finalize()
{
  if (this->Egl->Context != EGL_NO_CONTEXT)
  {
    this->MakeCurrent();
    this->ReleaseGraphicsResources(this);
  }
  this->DestroyContext();
}

vtkGlobalCubeOffscreenWindow* vtkGlobalCubeOffscreenWindow::NewHeadless(
  int device, int width, int height, std::string* error)
{
  vtkGlobalCubeOffscreenWindow* window = vtkGlobalCubeOffscreenWindow::New();
  window->SetDevice(device);
  window->SetSize(width, height);
  if (!window->InitializeContext())
  {
    if (error)
    {
      *error = window->GetContextError();
    }
    window->Delete();
    return nullptr;
  }
  return window;
}
