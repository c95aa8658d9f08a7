// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Distribution.h
 * The processes a run is divided among (MPI ranks under ParaView's pvbatch or pvserver): the
 * collectives the divided sweep needs (DistributedSweep.h). The core has no MPI; the VTK layer
 * implements this with a vtkMultiProcessController. Every process of a run calls the collectives
 * in the same order, with the same medium and settings.
 */
#ifndef globalcube_Distribution_h
#define globalcube_Distribution_h

#include <vector>

namespace globalcube
{

class Distribution
{
public:
  virtual ~Distribution() = default;

  /// This process's index among GetNumberOfProcesses().
  virtual int GetProcess() const = 0;
  virtual int GetNumberOfProcesses() const = 0;

  /// @p all: what every process passes as @p mine, concatenated in process order.
  virtual void AllGather(const std::vector<float>& mine, std::vector<float>& all) const = 0;
  virtual void AllGather(const std::vector<double>& mine, std::vector<double>& all) const = 0;
  /// Per element, the largest and the sum of @p values over the processes, in place.
  virtual void AllReduceMaximum(std::vector<double>& values) const = 0;
  virtual void AllReduceSum(std::vector<double>& values) const = 0;
};

} // namespace globalcube

#endif
