// SPDX-License-Identifier: BSD-3-Clause
#include "MonteCarlo.h"

#include "Distribution.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <random>

namespace globalcube
{
namespace
{
/// The depth, in diffusion lengths, below which an opaque voxel's light is not walked: what gets
/// out from there is below e^-23 of it (e^-40 where the walk is diffusive).
constexpr double OpaqueSkinDiffusionLengths = 40.0;

/// Uniform in (0, 1]: never 0, so -log is finite.
double Uniform(std::mt19937_64& rng)
{
  return (static_cast<double>(rng() >> 11) + 1.0) * (1.0 / 9007199254740992.0);
}

std::array<double, 3> IsotropicDirection(std::mt19937_64& rng)
{
  const double mu = 2.0 * Uniform(rng) - 1.0;
  const double phi = 2.0 * M_PI * Uniform(rng);
  const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  return { s * std::cos(phi), s * std::sin(phi), mu };
}

/// A direction scattered from @p d by the Henyey-Greenstein phase function with asymmetry @p g.
std::array<double, 3> HenyeyGreensteinDirection(
  const std::array<double, 3>& d, double g, std::mt19937_64& rng)
{
  if (g == 0.0)
  {
    return IsotropicDirection(rng);
  }
  const double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * Uniform(rng));
  const double mu = std::max(-1.0, std::min(1.0, (1.0 + g * g - s * s) / (2.0 * g)));
  const double phi = 2.0 * M_PI * Uniform(rng);
  const double sine = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  // An orthonormal frame (u, v, d).
  const std::array<double, 3> helper =
    std::fabs(d[0]) < 0.9 ? std::array<double, 3>{ 1, 0, 0 } : std::array<double, 3>{ 0, 1, 0 };
  std::array<double, 3> u = { d[1] * helper[2] - d[2] * helper[1],
    d[2] * helper[0] - d[0] * helper[2], d[0] * helper[1] - d[1] * helper[0] };
  const double norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u)
  {
    c /= norm;
  }
  const std::array<double, 3> v = { d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
    d[0] * u[1] - d[1] * u[0] };
  std::array<double, 3> out;
  for (int a = 0; a < 3; ++a)
  {
    out[a] = sine * std::cos(phi) * u[a] + sine * std::sin(phi) * v[a] + mu * d[a];
  }
  return out;
}

/// The tallies of one batch and one channel.
struct BatchTally
{
  std::vector<double> TrackLength; ///< per voxel, weighted path length
  double Absorbed = 0.0;
  double Escaped = 0.0;
};

/// Random walks of one channel.
class Walker
{
public:
  Walker(const Medium& medium, int channel, double opaqueExtinction)
    : TheMedium(medium)
    , Channel(channel)
    , OpaqueExtinction(opaqueExtinction)
  {
    const std::size_t voxels = medium.GetNumberOfVoxels();
    const int channels = medium.GetNumberOfChannels();
    const std::array<double, 3>& h = medium.GetSpacing();
    this->Cumulative.resize(voxels);
    this->Skins.assign(voxels, Skin());
    double total = 0.0;
    for (std::size_t v = 0; v < voxels; ++v)
    {
      const std::size_t n = v * channels + channel;
      const double sigma = this->Extinction(v);
      const double density = 4.0 * M_PI * sigma * medium.Emission[n];
      double sampled = medium.GetVoxelVolume();
      if (std::isinf(medium.Extinction[n]) && density > 0.0)
      {
        // Light born deeper than this in an opaque voxel does not get out: a walk of albedo a
        // spreads over the diffusion length 1 / (sigma sqrt(3 (1 - a))).
        const double albedo = medium.Albedo[n];
        const double diffusion = sigma * std::sqrt(3.0 * (1.0 - albedo));
        const double skin = albedo < 1.0 ? OpaqueSkinDiffusionLengths / diffusion : INFINITY;
        double core = 1.0;
        for (int a = 0; a < 3; ++a)
        {
          core *= std::max(0.0, h[a] - 2.0 * skin);
        }
        if (core > 0.0)
        {
          // The core's light is absorbed where it is born, after 1 / (1 - a) flights of 1 / sigma
          // on average: its absorption and track length are added, not walked.
          const double decay = std::min(sigma, diffusion);
          this->Skins[v] = { skin, decay, -std::expm1(-decay * skin),
            medium.GetVoxelVolume() - core };
          this->CorePower += density * core;
          this->CoreTracks.push_back({ v, density * core / (sigma * (1.0 - albedo)) });
          sampled -= core;
        }
      }
      total += density * sampled;
      this->Cumulative[v] = total;
    }
    this->SampledPower = total;
  }

  /// What the channel emits: the power walked and the opaque cores' power.
  double GetTotalPower() const { return this->SampledPower + this->CorePower; }

  void Run(long long histories, std::uint64_t seed, BatchTally& tally) const
  {
    std::mt19937_64 rng(seed);
    tally.TrackLength.assign(this->TheMedium.GetNumberOfVoxels(), 0.0);
    tally.Absorbed = this->CorePower;
    for (const CoreTrack& core : this->CoreTracks)
    {
      tally.TrackLength[core.Voxel] += core.Length;
    }
    if (this->SampledPower <= 0.0)
    {
      return;
    }
    const double share = this->SampledPower / static_cast<double>(histories);
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    const std::array<double, 3>& h = this->TheMedium.GetSpacing();
    for (long long history = 0; history < histories; ++history)
    {
      // Birth: a voxel chosen by emitted power, a uniform point in it (in the skin of an opaque
      // voxel with a core), an isotropic direction.
      const double pick = Uniform(rng) * this->SampledPower;
      std::size_t v = static_cast<std::size_t>(
        std::lower_bound(this->Cumulative.begin(), this->Cumulative.end(), pick) -
        this->Cumulative.begin());
      v = std::min(v, this->Cumulative.size() - 1);
      std::array<int, 3> cell = this->TheMedium.Coordinates(v);
      double weight = share;
      std::array<double, 3> x;
      if (this->Skins[v].Depth > 0.0)
      {
        double skinWeight = 1.0;
        x = SkinPoint(cell, h, this->Skins[v], rng, skinWeight);
        weight *= skinWeight;
      }
      else
      {
        for (int a = 0; a < 3; ++a)
        {
          x[a] = (cell[a] + Uniform(rng)) * h[a];
        }
      }
      std::array<double, 3> d = IsotropicDirection(rng);
      for (;;)
      {
        double tau = -std::log(Uniform(rng));
        bool collided = false;
        // Fly voxel by voxel until the sampled optical depth is spent or the grid is left.
        for (;;)
        {
          double exit = INFINITY;
          int exitAxis = 0;
          for (int a = 0; a < 3; ++a)
          {
            if (d[a] != 0.0)
            {
              const double wall = (d[a] > 0.0 ? cell[a] + 1 : cell[a]) * h[a];
              const double t = std::max(0.0, (wall - x[a]) / d[a]);
              if (t < exit)
              {
                exit = t;
                exitAxis = a;
              }
            }
          }
          const std::size_t q = this->TheMedium.Index(cell[0], cell[1], cell[2]);
          const double sigma = this->Extinction(q);
          if (sigma * exit >= tau)
          {
            const double s = tau / sigma;
            tally.TrackLength[q] += weight * s;
            for (int a = 0; a < 3; ++a)
            {
              x[a] += s * d[a];
            }
            collided = true;
            break;
          }
          tally.TrackLength[q] += weight * exit;
          tau -= sigma * exit;
          for (int a = 0; a < 3; ++a)
          {
            x[a] += exit * d[a];
          }
          cell[exitAxis] += d[exitAxis] > 0.0 ? 1 : -1;
          x[exitAxis] = (d[exitAxis] > 0.0 ? cell[exitAxis] : cell[exitAxis] + 1) * h[exitAxis];
          if (cell[exitAxis] < 0 || cell[exitAxis] >= extent[exitAxis])
          {
            break;
          }
        }
        if (!collided)
        {
          tally.Escaped += weight;
          break;
        }
        const std::size_t q = this->TheMedium.Index(cell[0], cell[1], cell[2]);
        const double albedo =
          this->TheMedium.Albedo[q * this->TheMedium.GetNumberOfChannels() + this->Channel];
        if (Uniform(rng) >= albedo)
        {
          tally.Absorbed += weight;
          break;
        }
        d = HenyeyGreensteinDirection(d,
          this->TheMedium.Anisotropy[q * this->TheMedium.GetNumberOfChannels() + this->Channel],
          rng);
      }
    }
  }

private:
  /// Where an opaque voxel's light is born: the layer of depth Depth under its faces, at a depth
  /// drawn with density Decay e^(-Decay u) (how the chance to get out falls), by weight.
  struct Skin
  {
    double Depth = 0.0; ///< 0: the voxel has no core, its light is born uniformly
    double Decay = 0.0;
    double Kept = 0.0;   ///< the share of the decay's density within Depth
    double Volume = 0.0; ///< the layer's volume, the voxel's less its core's
  };

  /**
   * A point of @p skin under the faces of voxel @p cell and its weight: a face picked by area, a
   * depth under it drawn from the decay, a uniform point across it. The slabs under the faces
   * overlap along the edges, so the weight is the uniform density of the layer over the mixture's
   * density at the point (its mean is 1).
   */
  static std::array<double, 3> SkinPoint(const std::array<int, 3>& cell,
    const std::array<double, 3>& h, const Skin& skin, std::mt19937_64& rng, double& weight)
  {
    const std::array<double, 3> area = { h[1] * h[2], h[0] * h[2], h[0] * h[1] };
    const double areas = 2.0 * (area[0] + area[1] + area[2]);
    const auto density = [&skin](double depth)
    { return skin.Decay * std::exp(-skin.Decay * depth) / skin.Kept; };
    const double pick = Uniform(rng) * 0.5 * areas;
    const int axis = pick <= area[0] ? 0 : pick <= area[0] + area[1] ? 1 : 2;
    std::array<double, 3> local;
    for (int a = 0; a < 3; ++a)
    {
      local[a] = Uniform(rng) * h[a];
    }
    const double depth = -std::log1p(-Uniform(rng) * skin.Kept) / skin.Decay;
    local[axis] = Uniform(rng) < 0.5 ? depth : h[axis] - depth;
    double mixture = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      mixture += (local[a] <= skin.Depth ? density(local[a]) : 0.0) +
        (local[a] >= h[a] - skin.Depth ? density(h[a] - local[a]) : 0.0);
    }
    weight = areas / (mixture * skin.Volume);
    return { cell[0] * h[0] + local[0], cell[1] * h[1] + local[1], cell[2] * h[2] + local[2] };
  }

  double Extinction(std::size_t voxel) const
  {
    const float sigma =
      this->TheMedium.Extinction[voxel * this->TheMedium.GetNumberOfChannels() + this->Channel];
    return std::isinf(sigma) ? this->OpaqueExtinction : sigma;
  }

  const Medium& TheMedium;
  int Channel;
  double OpaqueExtinction;
  std::vector<double> Cumulative;
  std::vector<Skin> Skins; ///< per voxel
  struct CoreTrack
  {
    std::size_t Voxel;
    double Length; ///< the core's power times the mean track length of its light
  };
  std::vector<CoreTrack> CoreTracks;
  double SampledPower = 0.0;
  double CorePower = 0.0;
};
} // namespace

MonteCarlo::MonteCarlo(const Medium& medium, const MonteCarloSettings& settings)
  : TheMedium(medium)
  , Settings(settings)
{
}

bool MonteCarlo::Solve(MonteCarloResult& result, const ProgressCallback& progress) const
{
  const auto start = std::chrono::steady_clock::now();
  const int channels = this->TheMedium.GetNumberOfChannels();
  const std::size_t voxels = this->TheMedium.GetNumberOfVoxels();
  const int batches = std::max(2, this->Settings.Batches);
  const long long perBatch = std::max(1LL, this->Settings.Histories / batches);
  const std::array<double, 3>& h = this->TheMedium.GetSpacing();
  const double opaqueExtinction =
    this->Settings.OpaqueOpticalThickness / std::min(h[0], std::min(h[1], h[2]));
  const double volume = this->TheMedium.GetVoxelVolume();

  MonteCarloResult computed;
  computed.Channels = channels;
  computed.IncidentRadiation.assign(voxels * channels, 0.0);
  computed.StandardError.assign(voxels * channels, 0.0);
  computed.EmittedPower.assign(channels, 0.0);
  computed.AbsorbedPower.assign(channels, 0.0);
  computed.EscapedPower.assign(channels, 0.0);
  // This process's batches: every GetNumberOfProcesses()-th from its own index. All processes
  // run as many rounds (some the last one empty), so that they meet in every reduction.
  const Distribution* const processes = this->Settings.Processes;
  const int count = processes ? processes->GetNumberOfProcesses() : 1;
  std::vector<int> own;
  for (int b = processes ? processes->GetProcess() : 0; b < batches; b += count)
  {
    own.push_back(b);
  }
  const int mostOwn = (batches + count - 1) / count;
  for (int c = 0; c < channels; ++c)
  {
    const Walker walker(this->TheMedium, c, opaqueExtinction);
    std::vector<BatchTally> tallies(batches);
    // Every batch has its own seed and tally: the result does not depend on the thread count,
    // nor on the number of processes. Batches run a few at a time, so that progress is reported
    // and an abort (on any process) is honoured.
    constexpr int batchesPerRound = 4;
    const vtkSMPTools::Config threads(this->Settings.NumberOfThreads, "STDThread", false);
    for (int first = 0; first < mostOwn; first += batchesPerRound)
    {
      const int end = std::min(mostOwn, first + batchesPerRound);
      const int last = std::min(static_cast<int>(own.size()), end);
      vtkSMPTools::LocalScope(threads,
        [&]()
        {
          vtkSMPTools::For(std::min(first, last), last, 1,
            [&](vtkIdType begin, vtkIdType stop)
            {
              for (vtkIdType n = begin; n < stop; ++n)
              {
                const int b = own[static_cast<std::size_t>(n)];
                const std::uint64_t seed = this->Settings.Seed * 0x9E3779B97F4A7C15ULL +
                  static_cast<std::uint64_t>(c * batches + b);
                walker.Run(perBatch, seed, tallies[b]);
              }
            });
        });
      bool going = !progress ||
        progress(static_cast<double>(c * mostOwn + end) / (static_cast<double>(channels) * mostOwn));
      if (processes)
      {
        std::vector<double> stopped = { going ? 0.0 : 1.0 };
        processes->AllReduceSum(stopped);
        going = stopped[0] == 0.0;
      }
      if (!going)
      {
        return false;
      }
    }
    computed.EmittedPower[c] = walker.GetTotalPower();
    // Per voxel the sum of the batches' G and of its squares, then what is absorbed and escapes,
    // over this process's batches and then over all processes.
    std::vector<double> sums(2 * voxels + 2, 0.0);
    for (int b : own)
    {
      const BatchTally& tally = tallies[b];
      for (std::size_t v = 0; v < voxels; ++v)
      {
        const double g = tally.TrackLength[v] / volume;
        sums[v] += g;
        sums[voxels + v] += g * g;
      }
      sums[2 * voxels] += tally.Absorbed;
      sums[2 * voxels + 1] += tally.Escaped;
    }
    if (processes)
    {
      processes->AllReduceSum(sums);
    }
    for (std::size_t v = 0; v < voxels; ++v)
    {
      const double mean = sums[v] / batches;
      const double variance = std::max(0.0, sums[voxels + v] / batches - mean * mean);
      computed.IncidentRadiation[v * channels + c] = mean;
      computed.StandardError[v * channels + c] = std::sqrt(variance / (batches - 1));
    }
    computed.AbsorbedPower[c] = sums[2 * voxels] / batches;
    computed.EscapedPower[c] = sums[2 * voxels + 1] / batches;
  }
  computed.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result = std::move(computed);
  return true;
}

double WalkDistance::GetEstimateError() const
{
  return std::sqrt(std::max(0.0, this->Raw * this->Raw - this->WalkError * this->WalkError));
}

namespace
{
template <typename Value>
WalkDistance Measure(
  const Medium& medium, const MonteCarloResult& walk, const std::vector<Value>& estimate)
{
  const std::size_t channels = static_cast<std::size_t>(medium.GetNumberOfChannels());
  double difference = 0.0;
  double reference = 0.0;
  double noise = 0.0;
  for (std::size_t n = 0; n < medium.GetNumberOfVoxels() * channels; ++n)
  {
    if (std::isinf(medium.Extinction[n]))
    {
      continue;
    }
    const double g = walk.IncidentRadiation[n];
    const double d = static_cast<double>(estimate[n]) - g;
    difference += d * d;
    reference += g * g;
    noise += walk.StandardError[n] * walk.StandardError[n];
  }
  WalkDistance distance;
  if (reference > 0.0)
  {
    distance.Raw = std::sqrt(difference / reference);
    distance.WalkError = std::sqrt(noise / reference);
  }
  return distance;
}
} // namespace

WalkDistance MeasureAgainstWalk(
  const Medium& medium, const MonteCarloResult& walk, const std::vector<float>& estimate)
{
  return Measure(medium, walk, estimate);
}

WalkDistance MeasureAgainstWalk(
  const Medium& medium, const MonteCarloResult& walk, const std::vector<double>& estimate)
{
  return Measure(medium, walk, estimate);
}

} // namespace globalcube
