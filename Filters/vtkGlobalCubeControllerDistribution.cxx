// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeControllerDistribution.h"

#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>

vtkGlobalCubeControllerDistribution::vtkGlobalCubeControllerDistribution(
  vtkMultiProcessController* controller)
  : Controller(controller)
{
}

int vtkGlobalCubeControllerDistribution::GetProcess() const
{
  return this->Controller->GetLocalProcessId();
}

int vtkGlobalCubeControllerDistribution::GetNumberOfProcesses() const
{
  return this->Controller->GetNumberOfProcesses();
}

template <typename Value>
void vtkGlobalCubeControllerDistribution::Gather(
  const std::vector<Value>& mine, std::vector<Value>& all) const
{
  const int processes = this->Controller->GetNumberOfProcesses();
  const vtkIdType length = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> lengths(processes);
  this->Controller->AllGather(&length, lengths.data(), 1);
  std::vector<vtkIdType> offsets(processes, 0);
  for (int p = 1; p < processes; ++p)
  {
    offsets[p] = offsets[p - 1] + lengths[p - 1];
  }
  all.resize(static_cast<std::size_t>(offsets.back() + lengths.back()));
  this->Controller->AllGatherV(mine.data(), all.data(), length, lengths.data(), offsets.data());
}

void vtkGlobalCubeControllerDistribution::AllGather(
  const std::vector<float>& mine, std::vector<float>& all) const
{
  this->Gather(mine, all);
}

void vtkGlobalCubeControllerDistribution::AllGather(
  const std::vector<double>& mine, std::vector<double>& all) const
{
  this->Gather(mine, all);
}

template <typename Value>
void vtkGlobalCubeControllerDistribution::Reduce(std::vector<Value>& values, int operation) const
{
  const std::vector<Value> mine = values;
  this->Controller->AllReduce(
    mine.data(), values.data(), static_cast<vtkIdType>(values.size()), operation);
}

void vtkGlobalCubeControllerDistribution::AllReduceMaximum(std::vector<double>& values) const
{
  this->Reduce(values, vtkCommunicator::MAX_OP);
}

void vtkGlobalCubeControllerDistribution::AllReduceSum(std::vector<double>& values) const
{
  this->Reduce(values, vtkCommunicator::SUM_OP);
}

void vtkGlobalCubeControllerDistribution::AllReduceSum(std::vector<std::int64_t>& values) const
{
  this->Reduce(values, vtkCommunicator::SUM_OP);
}
