// SPDX-License-Identifier: BSD-3-Clause
#include "Effects.h"

#include "SweepOperator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

namespace globalcube
{
namespace
{
/// Every property of channel @p c equals channel 0's in every voxel.
bool SameAsFirstChannel(const Medium& medium, int c)
{
  const int channels = medium.GetNumberOfChannels();
  for (const std::vector<float>* property :
    { &medium.Extinction, &medium.Albedo, &medium.Emission, &medium.Anisotropy })
  {
    for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
    {
      if ((*property)[v * channels + c] != (*property)[v * channels])
      {
        return false;
      }
    }
  }
  return true;
}

template <typename Value>
std::vector<Value> Replicate(const std::vector<Value>& gray, int channels)
{
  std::vector<Value> values(gray.size() * channels);
  for (std::size_t n = 0; n < gray.size(); ++n)
  {
    std::fill_n(values.begin() + n * channels, channels, gray[n]);
  }
  return values;
}

/// The voxels for which @p test holds in some channel.
template <typename Test>
std::vector<std::size_t> VoxelsWhere(const Medium& medium, Test&& test)
{
  std::vector<std::size_t> voxels;
  const int channels = medium.GetNumberOfChannels();
  for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
  {
    for (int c = 0; c < channels; ++c)
    {
      if (test(v * channels + c))
      {
        voxels.push_back(v);
        break;
      }
    }
  }
  return voxels;
}
} // namespace

bool IsThick(const Medium& medium, std::size_t n)
{
  const std::array<double, 3>& h = medium.GetSpacing();
  const double shortest = std::min({ h[0], h[1], h[2] });
  return static_cast<float>(medium.Extinction[n] * shortest) >= ThickOpticalSize;
}

std::vector<std::size_t> ScatteringVoxels(const Medium& medium)
{
  return VoxelsWhere(
    medium, [&](std::size_t n) { return medium.Albedo[n] > 0.0f && medium.Extinction[n] > 0.0f; });
}

std::vector<std::size_t> NonEmptyVoxels(const Medium& medium)
{
  std::vector<std::size_t> voxels;
  for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
  {
    if (!medium.IsEmpty(v))
    {
      voxels.push_back(v);
    }
  }
  return voxels;
}

bool RelaxScatteringOnly(const SolverSettings& settings, std::size_t scattering, std::size_t voxels)
{
  return settings.Shortcuts.ScatteringReceivers && settings.HierarchyLevels == 0 &&
    5 * scattering <= 4 * voxels;
}

EffectsAnalysis AnalyseEffects(const Medium& medium)
{
  EffectsAnalysis analysis;
  analysis.Channels = medium.GetNumberOfChannels();
  analysis.Voxels = medium.GetNumberOfVoxels();
  for (int c = 1; c < analysis.Channels && analysis.Gray; ++c)
  {
    analysis.Gray = SameAsFirstChannel(medium, c);
  }
  analysis.Scattering = ScatteringVoxels(medium).size();
  analysis.Empty = analysis.Voxels - NonEmptyVoxels(medium).size();
  analysis.Thick = VoxelsWhere(medium, [&](std::size_t n) { return IsThick(medium, n); }).size();
  analysis.Anisotropic =
    VoxelsWhere(medium, [&](std::size_t n) { return medium.Anisotropy[n] != 0.0f; }).size();
  for (float albedo : medium.Albedo)
  {
    analysis.LargestAlbedo = std::max<double>(analysis.LargestAlbedo, albedo);
  }
  // Each voxel's light: its Source times its emissivity 1 - exp(-sigma h), comparable between
  // thin and opaque voxels.
  const std::array<double, 3>& h = medium.GetSpacing();
  const double size = (h[0] + h[1] + h[2]) / 3.0;
  const int channels = medium.GetNumberOfChannels();
  std::vector<double> light;
  double total = 0.0;
  for (std::size_t v = 0; v < analysis.Voxels; ++v)
  {
    double sent = 0.0;
    for (int c = 0; c < channels; ++c)
    {
      const std::size_t n = v * channels + c;
      if (medium.Emission[n] > 0.0f && medium.Extinction[n] > 0.0f)
      {
        sent += medium.Emission[n] * -std::expm1(-static_cast<double>(medium.Extinction[n]) * size);
      }
    }
    if (sent > 0.0)
    {
      light.push_back(sent);
      total += sent;
    }
  }
  analysis.Emitting = light.size();
  std::sort(light.begin(), light.end(), std::greater<double>());
  double carried = 0.0;
  while (analysis.PowerCarriers < light.size() && carried < 0.9 * total)
  {
    carried += light[analysis.PowerCarriers++];
  }
  return analysis;
}

bool UsesDirectLight(const SolverSettings& settings, const EffectsAnalysis& analysis)
{
  switch (settings.DirectLight)
  {
    case DirectLighting::On:
      return analysis.Emitting > 0;
    case DirectLighting::Off:
      return false;
    case DirectLighting::Auto:
      break;
  }
  return analysis.Emitting > 0 &&
    static_cast<double>(analysis.PowerCarriers) <= CompactEmission * analysis.Voxels;
}

Medium FirstChannel(const Medium& medium)
{
  Medium gray(medium.GetExtent(), medium.GetSpacing(), 1);
  const int channels = medium.GetNumberOfChannels();
  for (std::size_t v = 0; v < medium.GetNumberOfVoxels(); ++v)
  {
    gray.Extinction[v] = medium.Extinction[v * channels];
    gray.Albedo[v] = medium.Albedo[v * channels];
    gray.Emission[v] = medium.Emission[v * channels];
    gray.Anisotropy[v] = medium.Anisotropy[v * channels];
  }
  return gray;
}

Medium IdenticalChannels(const Medium& gray, int channels)
{
  Medium medium(gray.GetExtent(), gray.GetSpacing(), channels);
  medium.Extinction = Replicate(gray.Extinction, channels);
  medium.Albedo = Replicate(gray.Albedo, channels);
  medium.Emission = Replicate(gray.Emission, channels);
  medium.Anisotropy = Replicate(gray.Anisotropy, channels);
  return medium;
}

void ReplicateChannels(SolverResult& result, int channels)
{
  result.Channels = channels;
  result.Faces = Replicate(result.Faces, channels);
  result.Radiosity = Replicate(result.Radiosity, channels);
  result.IncidentRadiation = Replicate(result.IncidentRadiation, channels);
  result.AbsorbedPowerDensity = Replicate(result.AbsorbedPowerDensity, channels);
  result.EmittedPower = Replicate(result.EmittedPower, channels);
  result.AbsorbedPower = Replicate(result.AbsorbedPower, channels);
  result.EscapedPower = Replicate(result.EscapedPower, channels);
  for (HierarchyLevel& level : result.Hierarchy)
  {
    level.Radiosity = Replicate(level.Radiosity, channels);
  }
}

bool SolveWithEffects(const Medium& medium, const SolverSettings& settings, SolverResult& result,
  const std::function<bool(const Medium&, SolverResult&)>& solve)
{
  const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  const EffectsAnalysis analysis = AnalyseEffects(medium);
  SolverResult computed;
  if (analysis.Channels > 1 && analysis.Gray && settings.Shortcuts.GrayChannels)
  {
    if (!solve(FirstChannel(medium), computed))
    {
      return false;
    }
    ReplicateChannels(computed, analysis.Channels);
  }
  else if (!solve(medium, computed))
  {
    return false;
  }
  computed.Effects = DescribeEffects(analysis, settings, computed);
  EstimateErrors(computed.Steps);
  computed.ErrorEstimate = computed.Steps.empty() ? 1.0 : computed.Steps.back().ErrorEstimate;
  computed.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result = std::move(computed);
  return true;
}

std::string DescribeEffects(
  const EffectsAnalysis& analysis, const SolverSettings& settings, const SolverResult& result)
{
  const SolverSettings::EffectShortcuts& shortcuts = settings.Shortcuts;
  const bool flat = settings.HierarchyLevels == 0;
  std::ostringstream text;
  if (analysis.Channels == 1)
  {
    text << "gray (1 channel)";
  }
  else if (analysis.Gray)
  {
    text << (shortcuts.GrayChannels ? "3 identical channels: solved as one"
                                    : "3 identical channels, all solved (GrayChannels off)");
  }
  else
  {
    text << "RGB (3 channels differ)";
  }
  text << "; ";
  if (analysis.Scattering == 0)
  {
    text << "no scattering: one transport pass";
  }
  else
  {
    text << "scattering in " << analysis.Scattering << " of " << analysis.Voxels
         << " voxels (largest albedo " << analysis.LargestAlbedo << "), relaxed by "
         << (result.Preconditioned ? "GMRES preconditioned by diffusion synthetic acceleration"
                                   : (result.Accelerated ? "GMRES" : "Jacobi sweeps"));
    if (RelaxScatteringOnly(settings, analysis.Scattering, analysis.Voxels))
    {
      text << ", only they gather in it, every voxel once at the end";
    }
  }
  if (!settings.IncidentRadiationEverywhere &&
    RelaxScatteringOnly(settings, analysis.Scattering, analysis.Voxels))
  {
    text << "; G not computed in the " << analysis.Empty << " empty voxels";
  }
  text << "; ";
  if (!shortcuts.IsotropicThinVoxels)
  {
    text << "six per-face values in every voxel (IsotropicThinVoxels off)";
  }
  else if (analysis.Thick == 0)
  {
    text << "no optically thick voxel: one isotropic value per voxel";
  }
  else
  {
    text << "six per-face values in " << analysis.Thick << " optically thick or opaque voxels, "
         << "one isotropic value in the other " << analysis.Voxels - analysis.Thick;
  }
  text << "; ";
  if (analysis.Anisotropic == 0)
  {
    text << (shortcuts.IsotropicPhase ? "isotropic phase (no Anisotropy)"
                                      : "phase tables everywhere (IsotropicPhase off)");
  }
  else
  {
    text << "Henyey-Greenstein phase in " << analysis.Anisotropic << " voxels";
  }
  text << "; ";
  if (result.Direct.Ran)
  {
    text << "direct light from " << analysis.Emitting << " emitting voxels by rays aimed at them ("
         << (settings.DirectLight == DirectLighting::On
                ? "DirectLight on"
                : "compact emission: 90% of it in " + std::to_string(analysis.PowerCarriers) +
                  " voxels")
         << ")";
    if (result.Direct.Lobes > 0)
    {
      text << ", its first scattering gathered as " << result.Direct.Lobes
           << " Henyey-Greenstein lobes (one per voxel and channel)";
    }
  }
  else if (analysis.Emitting == 0)
  {
    text << "nothing emits";
  }
  else
  {
    text << "the emitters gathered by the global cube ("
         << (settings.DirectLight == DirectLighting::Off
                ? std::string("DirectLight off")
                : "spread emission: 90% of it in " + std::to_string(analysis.PowerCarriers) +
                  " of " + std::to_string(analysis.Voxels) + " voxels")
         << ")";
  }
  if (!flat)
  {
    text << "; hierarchy of " << settings.HierarchyLevels << " levels";
  }
  return text.str();
}

} // namespace globalcube
