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

/**
 * How many of @p receivers receivers, each walking @p pixels rays, a pass over them on the CPU
 * (a sweep, the transport balance's backward pass) runs in one vtkSMPTools::For, between
 * progress reports and abort checks: enough rays that starting the threads costs little, and few
 * enough that a pass reports several times.
 */
std::size_t ReceiverBatch(std::size_t receivers, int pixels);

} // namespace globalcube

#endif
