// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkGlobalCubeControllerDistribution.h
 * The processes of a vtkMultiProcessController (MPI under pvbatch and pvserver, the dummy
 * controller of one process elsewhere) as the core's Distribution (Distribution.h).
 */
#ifndef vtkGlobalCubeControllerDistribution_h
#define vtkGlobalCubeControllerDistribution_h

#include "Distribution.h"

class vtkMultiProcessController;

class vtkGlobalCubeControllerDistribution : public globalcube::Distribution
{
public:
  /// @p controller must outlive this; it has at least one process.
  explicit vtkGlobalCubeControllerDistribution(vtkMultiProcessController* controller);

  int GetProcess() const override;
  int GetNumberOfProcesses() const override;
  void AllGather(const std::vector<float>& mine, std::vector<float>& all) const override;
  void AllGather(const std::vector<double>& mine, std::vector<double>& all) const override;
  void AllReduceMaximum(std::vector<double>& values) const override;
  void AllReduceSum(std::vector<double>& values) const override;
  void AllReduceSum(std::vector<std::int64_t>& values) const override;

private:
  template <typename Value>
  void Reduce(std::vector<Value>& values, int operation) const;
  template <typename Value>
  void Gather(const std::vector<Value>& mine, std::vector<Value>& all) const;

  vtkMultiProcessController* Controller;
};

#endif
