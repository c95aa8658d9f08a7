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

#include <cstddef>
#include <cstdint>
#include <utility>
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
  /// Fixed-point sums: exact, so the same for any number of processes.
  virtual void AllReduceSum(std::vector<std::int64_t>& values) const = 0;
};

/// Share @p process of @p processes of @p count items: a contiguous run, [first, second).
inline std::pair<std::size_t, std::size_t> ShareOf(
  std::size_t count, std::size_t process, std::size_t processes)
{
  return { count * process / processes, count * (process + 1) / processes };
}

/// This process's share of @p count items (all of them without @p processes).
inline std::pair<std::size_t, std::size_t> OwnShare(
  const Distribution* processes, std::size_t count)
{
  return processes ? ShareOf(count, static_cast<std::size_t>(processes->GetProcess()),
                       static_cast<std::size_t>(processes->GetNumberOfProcesses()))
                   : std::make_pair(std::size_t(0), count);
}

/**
 * @p values, @p width per item of @p count items, of which each process computed its own share
 * (OwnShare): every process's share gathered into every process's @p values. Nothing without
 * @p processes.
 */
template <typename Value>
void GatherShares(const Distribution* processes, std::size_t count, std::size_t width,
  std::vector<Value>& values)
{
  if (!processes)
  {
    return;
  }
  const std::pair<std::size_t, std::size_t> own = OwnShare(processes, count);
  const std::vector<Value> mine(
    values.begin() + own.first * width, values.begin() + own.second * width);
  // The shares, concatenated in process order, are the items in order.
  processes->AllGather(mine, values);
}

} // namespace globalcube

#endif
