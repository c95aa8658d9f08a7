// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RayMarchLimit.h
 * The raw ray-march rate of an OpenGL context, the limit `bench backends` compares the OpenGL
 * sweep backend with.
 */
#ifndef globalcube_bench_RayMarchLimit_h
#define globalcube_bench_RayMarchLimit_h

namespace globalcube
{
namespace bench
{

/**
 * Voxel steps per second of a fragment shader (Shaders/RayMarchFS.glsl) that only marches and
 * composites a float volume of @p size^3 voxels, @p steps steps per fragment over a 1024^2
 * target, on a headless window of @p device (vtkGlobalCubeOffscreenWindow::DeviceType). Throws
 * std::runtime_error where there is no such context or the shader does not compile.
 */
double MeasureRayMarchLimit(int device, int size, int steps);

} // namespace bench
} // namespace globalcube

#endif
