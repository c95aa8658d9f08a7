// SPDX-License-Identifier: BSD-3-Clause
#include "DirectLightSweep.h"

#include "CubeTables.h"
#include "DirectLight.h"
#include "TransportBalance.h"

#include <algorithm>
#include <cmath>

namespace globalcube
{
namespace
{
class DirectLightSweep : public SweepOperator
{
public:
  DirectLightSweep(std::unique_ptr<SweepOperator> scattered, const DirectLight& light,
    const TransportBalance& balance)
    : Scattered(std::move(scattered))
    , Light(light)
    , Balance(balance)
    , Channels(static_cast<std::size_t>(balance.Channels))
  {
  }

  void LoadFaces(const std::vector<float>& faces) override
  {
    this->Scattered->LoadFaces(faces);
    this->Loaded = faces;
  }
  void SetReceivers(const std::vector<std::size_t>& receivers) override
  {
    this->Receivers = receivers;
    this->Scattered->SetReceivers(receivers);
  }
  bool Sweep(const std::function<bool(double)>& progress, SweepTally& tally) override
  {
    if (!this->Scattered->Sweep(progress, tally))
    {
      return false;
    }
    this->Scattered->StoreFaces(this->Swept);
    const std::vector<float>& source = this->Light.GetSourceFaces();
    for (std::size_t n = 0; n < this->Swept.size(); ++n)
    {
      this->Swept[n] += source[n];
    }
    // The update of the faces with their source, over the receivers' faces.
    const std::size_t width = FaceCount * this->Channels;
    const auto largestUpdate = [&](std::size_t voxel, double largest)
    {
      for (std::size_t n = voxel * width; n < (voxel + 1) * width; ++n)
      {
        if (this->Swept[n] > 0.0f)
        {
          largest =
            std::max(largest, std::fabs(static_cast<double>(this->Swept[n]) - this->Loaded[n]) /
                this->Swept[n]);
        }
      }
      return largest;
    };
    double largest = 0.0;
    if (this->Receivers.empty())
    {
      for (std::size_t voxel = 0; voxel < this->Swept.size() / width; ++voxel)
      {
        largest = largestUpdate(voxel, largest);
      }
    }
    for (std::size_t voxel : this->Receivers)
    {
      largest = largestUpdate(voxel, largest);
    }
    tally.MaxUpdate = largest;
    this->Light.AddIncident(this->Receivers, tally);
    return true;
  }
  void ChainFaces() override { this->LoadFaces(this->Swept); }
  void StoreFaces(std::vector<float>& faces) override { faces = this->Swept; }
  void StoreOutputs(SweepOutputs& outputs) override
  {
    this->Scattered->StoreOutputs(outputs);
    outputs.Faces = this->Swept;
    // What the faces of b and the direct light add, which the scattered operator does not see.
    std::vector<double> sourceEscape;
    this->Balance.EscapedPower(this->Light.GetSourceFaces(), sourceEscape);
    this->Light.AddTo(outputs, sourceEscape);
  }
  std::string GetDeviceDescription() const override
  {
    return this->Scattered->GetDeviceDescription();
  }

private:
  std::unique_ptr<SweepOperator> Scattered;
  const DirectLight& Light;
  const TransportBalance& Balance;
  const std::size_t Channels;
  std::vector<std::size_t> Receivers;
  std::vector<float> Loaded;
  std::vector<float> Swept;
};
} // namespace

std::unique_ptr<SweepOperator> MakeDirectLightSweep(std::unique_ptr<SweepOperator> scattered,
  const DirectLight& light, const TransportBalance& balance)
{
  return std::make_unique<DirectLightSweep>(std::move(scattered), light, balance);
}

} // namespace globalcube
