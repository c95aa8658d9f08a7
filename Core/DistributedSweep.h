// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DistributedSweep.h
 * A sweep divided among processes (Distribution.h): each process gathers its own share of the
 * receivers with the operator it decorates, and after every sweep the processes exchange the new
 * faces of their receivers (and, for the outputs, the receivers' radiosity, G, absorbed, emitted
 * and escaped power), so that every process holds the whole answer, the same on all: the
 * relaxation, the oracles and the convergence test above it run unchanged and decide alike.
 */
#ifndef globalcube_DistributedSweep_h
#define globalcube_DistributedSweep_h

#include "SweepOperator.h"

#include <vector>

namespace globalcube
{
class Distribution;

/**
 * @p whole divided among the processes of @p processes, on a grid of @p voxels voxels and
 * @p channels channels. The receivers are shared in contiguous runs of about equal @p work (per
 * voxel, TransportBalance::GatherWork: rays near opaque surfaces end sooner), which must outlive
 * the operator.
 */
std::unique_ptr<SweepOperator> MakeDistributedSweep(std::unique_ptr<SweepOperator> whole,
  const Distribution& processes, std::size_t voxels, int channels,
  const std::vector<float>& work);

} // namespace globalcube

#endif
