// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CpuSweep.h
 * The CPU backend of the global cube: every pixel's ray walked with exact voxel traversal
 * (VoxelTraversal.h), receivers threaded with vtkSMPTools. The reference for the OpenGL backend.
 */
#ifndef globalcube_CpuSweep_h
#define globalcube_CpuSweep_h

#include "SweepOperator.h"

namespace globalcube
{

/// The CPU sweep of a run.
std::unique_ptr<SweepOperator> MakeCpuSweep(const SweepContext& context);

} // namespace globalcube

#endif
