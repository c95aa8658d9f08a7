// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGlobalCubeOpenGLSweepBackend
 * @brief   The OpenGL backend of the global cube: projection, reduction and update on the GPU.
 *
 * The same discretisation as the CPU backend (CpuSweep.h) -- the same pixel directions, tables,
 * traversal templates and per-face cell model -- run through VTK's OpenGL classes on a context of
 * its own: the headless EGL window (vtkGlobalCubeOffscreenWindow), or, in a process whose thread
 * already holds an X/GLX context (the ParaView GUI, where EGL cannot be made current), an
 * offscreen window from VTK's factory on the X display (the run summary's Device says which): the
 * scene's extinction, materials and face values in float vtkTextureObject 3D textures; the global
 * cubes of a batch of receivers as R x R tiles of an atlas in a float vtkOpenGLFramebufferObject;
 * fragment-shader passes through vtkOpenGLQuadHelper (Shaders/*.glsl, embedded at build time):
 *  - extinction (once per run): the cell model's sums that depend on a voxel's extinction alone;
 *  - expansion: the faces each direction octant sees, as the transport balance shows them;
 *  - projection: every pixel's ray marched along its traversal template and composited;
 *  - reduction + update: each receiver applies the correction tables to its tile and writes its
 *    new faces into the 3D face textures (per z slice and channel);
 *  - convergence: the largest relative update per row, the only read-back of a Jacobi sweep.
 * Faces stay on the GPU between Jacobi sweeps; the outputs are read back once at the end.
 * The batch size adapts to the context's texture limits and to AtlasMemory. The module registers
 * this class as the override of vtkGlobalCubeSweepBackend with VTK's object factory.
 */
#ifndef vtkGlobalCubeOpenGLSweepBackend_h
#define vtkGlobalCubeOpenGLSweepBackend_h

#include "vtkGlobalCubeBackendOpenGLModule.h" // For export macro
#include "vtkGlobalCubeSweepBackend.h"
#include "vtkSmartPointer.h" // For the window

class vtkOpenGLRenderWindow;

class VTKGLOBALCUBEBACKENDOPENGL_EXPORT vtkGlobalCubeOpenGLSweepBackend
  : public vtkGlobalCubeSweepBackend
{
public:
  static vtkGlobalCubeOpenGLSweepBackend* New();
  vtkTypeMacro(vtkGlobalCubeOpenGLSweepBackend, vtkGlobalCubeSweepBackend);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// GPU memory for the atlas of one batch of receivers, in MiB (default 256).
  vtkSetClampMacro(AtlasMemory, int, 1, 65536);
  vtkGetMacro(AtlasMemory, int);
  ///@}

  ///@{
  /**
   * The headless context's device (Device: AUTO_DEVICE, SOFTWARE for Mesa's llvmpipe, GPU through
   * EGL's device platform), its "vendor | renderer | version", whether it is hardware; the sweep
   * operator on it.
   */
  std::string CheckSupport(const std::array<int, 3>& extent, int channels, int resolution) override;
  std::string GetDeviceDescription() const override;
  bool IsHardware() const override;
  std::unique_ptr<globalcube::SweepOperator> CreateSweep(
    const globalcube::SweepContext& context) override;
  ///@}

protected:
  vtkGlobalCubeOpenGLSweepBackend();
  ~vtkGlobalCubeOpenGLSweepBackend() override;

private:
  vtkGlobalCubeOpenGLSweepBackend(const vtkGlobalCubeOpenGLSweepBackend&) = delete;
  void operator=(const vtkGlobalCubeOpenGLSweepBackend&) = delete;

  /// The context: the headless EGL window, else an offscreen window of VTK's factory. False, with
  /// the reason in @p error, where neither can be made for Device.
  bool MakeContext(std::string& error);

  int AtlasMemory = 256;
  vtkSmartPointer<vtkOpenGLRenderWindow> Window;
  int WindowDevice = AUTO_DEVICE; ///< the Device the window was made for
  bool Hardware = false;
  std::string Description; ///< "vendor | renderer | version (the window)"
};

#endif
