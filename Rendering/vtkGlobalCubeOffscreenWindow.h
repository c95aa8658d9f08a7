// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGlobalCubeOffscreenWindow
 * @brief   A headless OpenGL render window on EGL: no X server, no DISPLAY.
 *
 * ParaView 5.11's VTK on Debian is built for X only: it loads OpenGL through GLEW built for GLX,
 * and an OSMesa context is invisible to glvnd's dispatch (docs/method.md §7b). Mesa's software
 * rasteriser (llvmpipe) and NVIDIA's driver both run headless through EGL, so this window creates
 * an EGL context itself -- Mesa's surfaceless platform, or the EGL device platform for a GPU --
 * and renders into VTK's own offscreen framebuffers. GLEW reports GLEW_ERROR_NO_GLX_DISPLAY on
 * such a context after it has loaded every OpenGL entry point (only its GLX part fails), so the
 * context initialisation accepts that code.
 *
 * The window renders ordinary VTK scenes (regression images, the main job's pictures) and serves
 * the global cube's OpenGL backend. NewHeadless() gives a ready window in one call.
 */
#ifndef vtkGlobalCubeOffscreenWindow_h
#define vtkGlobalCubeOffscreenWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkGlobalCubeRenderingModule.h" // for export macro

#include <string> // for the renderer description

class VTKGLOBALCUBERENDERING_EXPORT vtkGlobalCubeOffscreenWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkGlobalCubeOffscreenWindow* New();
  vtkTypeMacro(vtkGlobalCubeOffscreenWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Which OpenGL implementation the context comes from.
  enum DeviceType
  {
    /// A GPU through the EGL device platform where there is one, else the software renderer.
    AUTO = 0,
    /// Mesa's llvmpipe through EGL's surfaceless platform.
    SOFTWARE = 1,
    /// A hardware device through EGL's device platform (an error where there is none).
    GPU = 2
  };

  ///@{
  /**
   * The device the context is created on (default AUTO). Takes effect when the context is created,
   * i.e. before the first Render() or InitializeContext().
   */
  vtkSetClampMacro(Device, int, AUTO, GPU);
  vtkGetMacro(Device, int);
  ///@}

  /**
   * Create the EGL context and make it current (done by the first Render() otherwise).
   * Returns false, with the reason in GetContextError(), when no context can be made.
   */
  bool InitializeContext();

  /// Why the last InitializeContext() failed (empty when it did not).
  const char* GetContextError() const { return this->ContextError.c_str(); }

  /// "vendor | renderer | version" of the current context (empty before it exists).
  const char* GetRendererDescription() const { return this->RendererDescription.c_str(); }

  /// True once the context is a hardware device, false for the software renderer.
  vtkGetMacro(IsHardware, bool);

  /**
   * A headless window ready to render, on @p device: the context is created, the window is
   * offscreen and @p width x @p height. Returns nullptr when no context can be made (the reason
   * then goes to @p error when given). The caller owns the returned reference.
   */
  static vtkGlobalCubeOffscreenWindow* NewHeadless(
    int device = AUTO, int width = 300, int height = 300, std::string* error = nullptr);

  ///@{
  /// The EGL context is made current by this window itself (no WindowMakeCurrentEvent observer).
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  void Frame() override;
  void Render() override;
  void OpenGLInitContext() override;
  void Finalize() override;
  ///@}

  /// VTK's own framebuffers are RGBA8 (there is no window-system framebuffer to query).
  int GetColorBufferSizes(int* rgba) override;

protected:
  vtkGlobalCubeOffscreenWindow();
  ~vtkGlobalCubeOffscreenWindow() override;

private:
  vtkGlobalCubeOffscreenWindow(const vtkGlobalCubeOffscreenWindow&) = delete;
  void operator=(const vtkGlobalCubeOffscreenWindow&) = delete;

  bool CreateContext();
  void DestroyContext();

  struct EglState;
  EglState* Egl;
  int Device = AUTO;
  bool IsHardware = false;
  std::string ContextError;
  std::string RendererDescription;
};

#endif
