// SPDX-License-Identifier: BSD-3-Clause
#include "DistributedSweep.h"

#include "CubeTables.h"
#include "Distribution.h"

#include <algorithm>
#include <chrono>
#include <numeric>

namespace globalcube
{
namespace
{
class DistributedSweep : public SweepOperator
{
public:
  DistributedSweep(std::unique_ptr<SweepOperator> whole, const Distribution& processes,
    std::size_t voxels, int channels, const std::vector<float>& work)
    : Whole(std::move(whole))
    , Processes(processes)
    , Voxels(voxels)
    , Channels(static_cast<std::size_t>(channels))
    , Work(work)
  {
    this->SetReceivers({});
  }

  void LoadFaces(const std::vector<float>& faces) override
  {
    this->Loaded = faces;
    this->Whole->LoadFaces(faces);
  }
  void SetReceivers(const std::vector<std::size_t>& receivers) override
  {
    this->Receivers = receivers;
    if (this->Receivers.empty())
    {
      this->Receivers.resize(this->Voxels);
      std::iota(this->Receivers.begin(), this->Receivers.end(), std::size_t(0));
    }
    // Each process takes the receivers whose work, accumulated in order, falls in its share of
    // the whole by its middle: contiguous runs of about equal work, the same on every process.
    double total = 0.0;
    for (std::size_t r : this->Receivers)
    {
      total += this->Work[r];
    }
    const double process = this->Processes.GetProcess();
    const double processes = this->Processes.GetNumberOfProcesses();
    this->Own.clear();
    double before = 0.0;
    for (std::size_t r : this->Receivers)
    {
      const double middle = before + 0.5 * this->Work[r];
      if (middle * processes >= process * total && middle * processes < (process + 1) * total)
      {
        this->Own.push_back(r);
      }
      before += this->Work[r];
    }
    if (!this->Own.empty())
    {
      this->Whole->SetReceivers(this->Own);
    }
  }

  bool Sweep(const std::function<bool(double)>& progress, SweepTally& tally) override
  {
    tally = SweepTally();
    // A process with no receivers (more processes than receivers) only takes part in the
    // exchange; an abort on any process stops all of them after this sweep.
    const Clock::time_point start = Clock::now();
    const bool swept = this->Own.empty() || this->Whole->Sweep(progress, tally);
    const double gathering = Seconds(start);
    std::vector<double> sums = { swept ? 0.0 : 1.0, tally.VoxelSteps, tally.IncidentChange,
      tally.Incident, gathering };
    this->Processes.AllReduceSum(sums);
    std::vector<double> largest = { tally.MaxUpdate, gathering };
    this->Processes.AllReduceMaximum(largest);
    if (sums[0] > 0.0)
    {
      return false;
    }
    tally.VoxelSteps = sums[1];
    tally.IncidentChange = sums[2];
    tally.Incident = sums[3];
    tally.MeanGatherSeconds = sums[4] / this->Processes.GetNumberOfProcesses();
    tally.MaxUpdate = largest[0];
    tally.SlowestGatherSeconds = largest[1];
    // The reductions above waited for the slowest process: from here on, the exchange itself.
    const Clock::time_point exchange = Clock::now();
    std::vector<float> faces;
    this->Whole->StoreFaces(faces);
    this->Swept = this->Loaded;
    tally.ExchangedBytes = this->Exchange(faces, FaceCount * this->Channels, this->Swept);
    tally.ExchangeSeconds = Seconds(exchange);
    return true;
  }
  void ChainFaces() override { this->LoadFaces(this->Swept); }
  void StoreFaces(std::vector<float>& faces) override { faces = this->Swept; }
  void StoreOutputs(SweepOutputs& outputs) override
  {
    this->Whole->StoreOutputs(outputs);
    outputs.Faces = this->Swept;
    for (std::vector<float>* values :
      { &outputs.Radiosity, &outputs.IncidentRadiation, &outputs.AbsorbedPowerDensity })
    {
      this->Exchange(*values, this->Channels, *values);
    }
    for (std::vector<double>* values : { &outputs.Emitted, &outputs.Absorbed, &outputs.Escaped })
    {
      this->Exchange(*values, this->Channels, *values);
    }
  }
  std::string GetDeviceDescription() const override
  {
    return this->Whole->GetDeviceDescription() + " on each of " +
      std::to_string(this->Processes.GetNumberOfProcesses()) + " processes";
  }

private:
  /// The @p width values per voxel of this process's receivers in @p mine, and every process's
  /// into @p all (which may be @p mine: this process's values are packed before any is written).
  /// Returns the bytes this process received.
  template <typename Value>
  double Exchange(const std::vector<Value>& mine, std::size_t width, std::vector<Value>& all) const
  {
    std::vector<Value> packed(this->Own.size() * width);
    for (std::size_t r = 0; r < this->Own.size(); ++r)
    {
      std::copy_n(mine.begin() + this->Own[r] * width, width, packed.begin() + r * width);
    }
    std::vector<Value> gathered;
    this->Processes.AllGather(packed, gathered);
    // The processes' receivers, concatenated in process order, are the receivers in order.
    for (std::size_t r = 0; r < this->Receivers.size(); ++r)
    {
      std::copy_n(gathered.begin() + r * width, width, all.begin() + this->Receivers[r] * width);
    }
    return static_cast<double>((gathered.size() - packed.size()) * sizeof(Value));
  }
  using Clock = std::chrono::steady_clock;
  static double Seconds(Clock::time_point since)
  {
    return std::chrono::duration<double>(Clock::now() - since).count();
  }

  std::unique_ptr<SweepOperator> Whole;
  const Distribution& Processes;
  const std::size_t Voxels;
  const std::size_t Channels;
  const std::vector<float>& Work; ///< per voxel (TransportBalance::GatherWork)
  std::vector<std::size_t> Receivers; ///< of all processes, ascending
  std::vector<std::size_t> Own;       ///< this process's share of them
  std::vector<float> Loaded;
  std::vector<float> Swept;
};
} // namespace

std::unique_ptr<SweepOperator> MakeDistributedSweep(std::unique_ptr<SweepOperator> whole,
  const Distribution& processes, std::size_t voxels, int channels, const std::vector<float>& work)
{
  return std::make_unique<DistributedSweep>(std::move(whole), processes, voxels, channels, work);
}

} // namespace globalcube
