// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FixedPointSums.h
 * Sums of non-negative doubles that threads add to in any order: integer sums do not depend on
 * the order of their terms, so a pass gives the same sums for any number of threads and
 * processes.
 */
#ifndef globalcube_FixedPointSums_h
#define globalcube_FixedPointSums_h

#include "Distribution.h"

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace globalcube
{

class FixedPointSums
{
public:
  /// @p count sums, each at most about 100 times @p largest (2^56 units stand for @p largest).
  FixedPointSums(std::size_t count, double largest)
    : Sums(count)
    , Scale(largest > 0.0 ? std::ldexp(1.0, 56) / largest : 1.0)
  {
    for (std::atomic<std::int64_t>& sum : this->Sums)
    {
      sum.store(0, std::memory_order_relaxed);
    }
  }
  void Add(std::size_t n, double value)
  {
    this->Sums[n].fetch_add(std::llround(value * this->Scale), std::memory_order_relaxed);
  }
  double Get(std::size_t n) const
  {
    return static_cast<double>(this->Sums[n].load(std::memory_order_relaxed)) / this->Scale;
  }
  /// The sums of every process's, in every process.
  void Reduce(const Distribution& processes)
  {
    std::vector<std::int64_t> sums(this->Sums.size());
    for (std::size_t n = 0; n < sums.size(); ++n)
    {
      sums[n] = this->Sums[n].load(std::memory_order_relaxed);
    }
    processes.AllReduceSum(sums);
    for (std::size_t n = 0; n < sums.size(); ++n)
    {
      this->Sums[n].store(sums[n], std::memory_order_relaxed);
    }
  }

private:
  std::vector<std::atomic<std::int64_t>> Sums;
  const double Scale;
};

} // namespace globalcube

#endif
