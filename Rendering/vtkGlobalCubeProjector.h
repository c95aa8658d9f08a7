// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGlobalCubeProjector
 * @brief   The OpenGL backend of the global cube: projection, reduction and update on the GPU.
 *
 * The same discretisation as the CPU backend (CpuSweep.h) -- the same pixel directions, tables,
 * traversal templates and per-face cell model -- run through VTK's OpenGL classes on a headless
 * context (vtkGlobalCubeOffscreenWindow): the scene's extinction, materials and face values in
 * float vtkTextureObject 3D textures; the global cubes of a batch of receivers as R x R tiles of
 * an atlas in a float vtkOpenGLFramebufferObject; three fragment-shader passes through
 * vtkOpenGLQuadHelper (Shaders/*.glsl, embedded at build time):
 *  - projection: every pixel's ray marched along its traversal template and composited;
 *  - reduction + update: each receiver applies the correction tables to its tile and writes its
 *    new faces into the 3D face textures (per z slice and channel);
 *  - convergence: the largest relative update per slice, the only read-back of a Jacobi sweep.
 * Faces stay on the GPU between Jacobi sweeps; the outputs are read back once at the end.
 * The batch size adapts to the context's texture limits and to AtlasMemory.
 */
#ifndef vtkGlobalCubeProjector_h
#define vtkGlobalCubeProjector_h

#include "vtkGlobalCubeModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the window

#include <array>  // for extents
#include <memory> // for the sweep operator
#include <string> // for messages

class vtkGlobalCubeOffscreenWindow;
namespace globalcube
{
class SweepOperator;
struct SweepContext;
}

class VTKGLOBALCUBE_EXPORT vtkGlobalCubeProjector : public vtkObject
{
public:
  static vtkGlobalCubeProjector* New();
  vtkTypeMacro(vtkGlobalCubeProjector, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The device of the headless context (vtkGlobalCubeOffscreenWindow::DeviceType, default AUTO).
   * A change takes effect with the next context.
   */
  vtkSetClampMacro(Device, int, 0, 2);
  vtkGetMacro(Device, int);
  ///@}

  ///@{
  /// GPU memory for the atlas of one batch of receivers, in MiB (default 256).
  vtkSetClampMacro(AtlasMemory, int, 1, 65536);
  vtkGetMacro(AtlasMemory, int);
  ///@}

  /**
   * Make the context (once) and check that it offers what the shaders need for a medium of
   * @p extent voxels, @p channels channels and frame-buffer size @p resolution. Returns an empty
   * string when it does, else the reason in one sentence.
   */
  std::string CheckSupport(const std::array<int, 3>& extent, int channels, int resolution);

  /// "vendor | renderer | version" of the context (empty before CheckSupport).
  std::string GetDeviceDescription() const;

  /// Whether the context (made by CheckSupport) is a hardware GPU rather than a software renderer.
  bool IsHardware() const;

  /**
   * The sweep operator of a run on this context (call CheckSupport first). Throws
   * std::runtime_error when the medium does not fit the device. The projector must outlive it.
   */
  std::unique_ptr<globalcube::SweepOperator> CreateSweep(const globalcube::SweepContext& context);

  /**
   * The raw ray-march limit of the context: a fragment shader that only marches and composites
   * a float 3D texture of @p size^3 voxels, @p steps steps per fragment over a 1024^2 target.
   * Returns voxel steps per second (0 when no context).
   */
  double MeasureRayMarchLimit(int size, int steps);

protected:
  vtkGlobalCubeProjector();
  ~vtkGlobalCubeProjector() override;

private:
  vtkGlobalCubeProjector(const vtkGlobalCubeProjector&) = delete;
  void operator=(const vtkGlobalCubeProjector&) = delete;

  int Device = 0;
  int AtlasMemory = 256;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> Window;
  std::string ContextError;
};

#endif
