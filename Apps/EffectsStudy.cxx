// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube bench effects`: what each shortcut of the effects analysis (Effects.h, DESIGN.md §6)
 * saves. Every shortcut runs on a scene that allows it, with the shortcut and with the full model,
 * in one run: seconds, their ratio and the largest relative difference of G between the two.
 */
#include "Studies.h"

#include "CommandLine.h"
#include "Plot.h"

#include "Effects.h"
#include "SceneLibrary.h"

#include <cstdio>
#include <functional>
#include <sstream>

namespace globalcube
{
namespace cli
{
namespace
{
/// A shortcut, the scene that allows it and how to switch it off.
struct ShortcutCase
{
  const char* Name;
  const char* Scene;
  Medium TheMedium;
  std::function<void(SolverSettings&)> FullModel;
};

/// The lounge with its thin air emptied (sigma_t = 0 below ThickOpticalSize): walls, furniture and
/// lamps in vacuum, where most voxels do not scatter.
Medium EmptiedLounge(int size)
{
  Medium medium = ToMedium(SceneLibrary::Make("lounge", size));
  for (std::size_t n = 0; n < medium.Extinction.size(); ++n)
  {
    if (!IsThick(medium, n))
    {
      medium.Extinction[n] = 0.0f;
    }
  }
  return medium;
}
} // namespace

int BenchEffects(const Options& options)
{
  const long long size = options.Integer("--size", 24);
  const long long frameBufferSize = options.Integer("--framebuffer", 8);
  const double tolerance = options.Number("--tolerance", 1e-4);
  if (size < 2 || size > 1024 || frameBufferSize < 1 || frameBufferSize > 1024 ||
    !(tolerance > 0.0 && tolerance < 1.0))
  {
    throw UsageError("need 2 <= --size <= 1024, 1 <= --framebuffer <= 1024 and --tolerance in "
                     "(0, 1)");
  }
  const int n = static_cast<int>(size);
  const double across = static_cast<double>(n);
  std::vector<ShortcutCase> cases;
  cases.push_back({ "gray channels", "lounge channel 0 as 3 identical channels",
    IdenticalChannels(FirstChannel(ToMedium(SceneLibrary::Make("lounge", n))), 3),
    [](SolverSettings& s) { s.Shortcuts.GrayChannels = false; } });
  cases.push_back({ "scattering receivers", "lounge with its thin air emptied", EmptiedLounge(n),
    [](SolverSettings& s) { s.Shortcuts.ScatteringReceivers = false; } });
  cases.push_back({ "one transport pass", "isothermal cube (albedo 0)",
    ToMedium(SceneLibrary::Make("isothermal-cube", n)),
    [](SolverSettings& s) { s.Shortcuts.ScatteringReceivers = false; } });
  cases.push_back({ "isotropic thin voxels", "scattering cube 0.04 mean free paths per voxel",
    ToMedium(
      SceneLibrary::Make("scattering-cube", n, { { "beta", 0.04 * across }, { "albedo", 0.9 } })),
    [](SolverSettings& s) { s.Shortcuts.IsotropicThinVoxels = false; } });
  cases.push_back({ "isotropic phase", "scattering cube 1 mean free path per voxel g 0",
    ToMedium(SceneLibrary::Make("scattering-cube", n, { { "beta", across } })),
    [](SolverSettings& s) { s.Shortcuts.IsotropicPhase = false; } });

  std::printf("bench effects: %lld^3 voxels, R = %lld, tolerance %g, CPU backend; each shortcut "
              "against the full model, in one run\n",
    size, frameBufferSize, tolerance);
  std::printf("%-22s %-44s %9s %9s %8s %8s %8s %12s\n", "shortcut", "scene", "with (s)", "full (s)",
    "speedup", "sweeps", "full", "G difference");
  std::ostringstream csv;
  csv << "shortcut,scene,seconds,full_model_seconds,speedup,sweeps,full_model_sweeps,"
         "largest_relative_difference_g\n";
  Plot plot;
  plot.Title = "Seconds with each shortcut and with the full model";
  plot.XLabel = "shortcut (1 gray, 2 receivers, 3 one pass, 4 thin voxels, 5 phase)";
  plot.YLabel = "seconds";
  plot.Series = { { "shortcut", {}, {}, true }, { "full model", {}, {}, true } };
  for (std::size_t c = 0; c < cases.size(); ++c)
  {
    const ShortcutCase& shortcut = cases[c];
    SolverSettings settings;
    settings.FrameBufferSize = static_cast<int>(frameBufferSize);
    settings.ConvergenceTolerance = tolerance;
    SolverSettings full = settings;
    shortcut.FullModel(full);
    double seconds = 0.0;
    double fullSeconds = 0.0;
    const SolverResult with = TimedSolve(shortcut.TheMedium, settings, seconds);
    const SolverResult without = TimedSolve(shortcut.TheMedium, full, fullSeconds);
    const double difference =
      MaximumRelativeError(with.IncidentRadiation, without.IncidentRadiation, 1e-6);
    std::printf("%-22s %-44s %9.2f %9.2f %7.2fx %8d %8d %12.2e\n", shortcut.Name, shortcut.Scene,
      seconds, fullSeconds, fullSeconds / seconds, with.Iterations, without.Iterations, difference);
    std::fflush(stdout);
    csv << shortcut.Name << "," << shortcut.Scene << "," << seconds << "," << fullSeconds << ","
        << fullSeconds / seconds << "," << with.Iterations << "," << without.Iterations << ","
        << difference << "\n";
    plot.Series[0].X.push_back(static_cast<double>(c + 1));
    plot.Series[0].Y.push_back(seconds);
    plot.Series[1].X.push_back(static_cast<double>(c + 1));
    plot.Series[1].Y.push_back(fullSeconds);
  }
  WriteStudy(options, "effects", csv.str(), plot);
  return 0;
}

} // namespace cli
} // namespace globalcube
