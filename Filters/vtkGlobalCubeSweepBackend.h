// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGlobalCubeSweepBackend
 * @brief   abstract accelerated backend of the global cube's sweep, found through VTK's object
 * factory
 *
 * vtkGlobalCubeRadiosity runs its sweeps on the CPU backend of the core (CpuSweep.h) unless a
 * module that IMPLEMENTS GlobalCube::Filters registers an override of this class with VTK's
 * object factory: New() returns that override, or nullptr where no such module is linked (a
 * ParaView server without OpenGL still runs the filter on the CPU). GlobalCube::BackendOpenGL
 * (vtkGlobalCubeOpenGLSweepBackend) is such a module; a CUDA or VTK-m backend would be another.
 *
 * An implementation computes the same discretisation as the CPU backend: the filter's tests
 * compare the two.
 */
#ifndef vtkGlobalCubeSweepBackend_h
#define vtkGlobalCubeSweepBackend_h

#include "vtkGlobalCubeFiltersModule.h" // For export macro
#include "vtkObject.h"

#include "Settings.h"      // For the device choices
#include "SweepOperator.h" // For SweepOperatorFactory

#include <array>  // For extents
#include <memory> // For the sweep operator
#include <string> // For messages

class VTKGLOBALCUBEFILTERS_EXPORT vtkGlobalCubeSweepBackend : public vtkObject
{
public:
  /// The registered implementation, or nullptr where none is (the caller owns the reference).
  static vtkGlobalCubeSweepBackend* New();
  vtkTypeMacro(vtkGlobalCubeSweepBackend, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Where the backend's device comes from (globalcube::Device).
  enum DeviceType
  {
    /// a GPU where there is one, else a software implementation
    AUTO_DEVICE = 0,
    /// a software implementation on the CPU's cores
    SOFTWARE = 1,
    /// a GPU (an error where there is none)
    GPU = 2
  };

  ///@{
  /// The device (DeviceType, default AUTO_DEVICE); a change takes effect with the next device.
  vtkSetClampMacro(Device, int, AUTO_DEVICE, GPU);
  vtkGetMacro(Device, int);
  ///@}

  /**
   * Make the device (once) and check that it can run a medium of @p extent voxels, @p channels
   * channels and frame-buffer size @p resolution. Returns an empty string when it can, else the
   * reason in one sentence.
   */
  virtual std::string CheckSupport(
    const std::array<int, 3>& extent, int channels, int resolution) = 0;

  /// What the sweeps run on, for the run summary (empty before CheckSupport).
  virtual std::string GetDeviceDescription() const = 0;

  /// Whether the device (made by CheckSupport) is a hardware accelerator, not a software renderer.
  virtual bool IsHardware() const = 0;

  /**
   * The sweep operator of a run on this device (call CheckSupport first). Throws
   * std::runtime_error when the medium does not fit the device. The backend must outlive it.
   */
  virtual std::unique_ptr<globalcube::SweepOperator> CreateSweep(
    const globalcube::SweepContext& context) = 0;

  /// CreateSweep as the solvers take it; this backend must outlive the factory.
  globalcube::SweepOperatorFactory GetSweepFactory();

protected:
  vtkGlobalCubeSweepBackend();
  ~vtkGlobalCubeSweepBackend() override;

  int Device = AUTO_DEVICE;

private:
  vtkGlobalCubeSweepBackend(const vtkGlobalCubeSweepBackend&) = delete;
  void operator=(const vtkGlobalCubeSweepBackend&) = delete;
};

#endif
