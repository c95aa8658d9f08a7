// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube-bench effects`: what each shortcut of the effects analysis (Effects.h,
 * docs/method.md §7d) saves. Every shortcut runs on a scene that allows it, with the shortcut and
 * with the full model, in one run: seconds, their ratio and the largest relative difference of G
 * between the two.
 */
#include "Studies.h"

#include "Measures.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"

#include "Effects.h"
#include "SceneLibrary.h"

#include <functional>
#include <memory>
#include <sstream>

namespace globalcube
{
namespace bench
{
namespace
{
struct EffectsOptions
{
  int Size = 24;
  int FrameBufferSize = 8;
  double Tolerance = defaults::ConvergenceTolerance;
  ReportFiles Report;
};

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

struct EffectsRow
{
  const ShortcutCase* Case = nullptr;
  double Seconds = 0.0;
  double FullModelSeconds = 0.0;
  int Sweeps = 0;
  int FullModelSweeps = 0;
  double Difference = 0.0;
};

class EffectsStudy : public Study<EffectsOptions, ShortcutCase, EffectsRow>
{
public:
  using Study::Study;

  std::vector<ShortcutCase> Plan() override
  {
    const int n = this->Options.Size;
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
    return cases;
  }

  std::string Describe() const override
  {
    std::ostringstream text;
    text << "bench effects: " << this->Options.Size
         << "^3 voxels, R = " << this->Options.FrameBufferSize << ", tolerance "
         << this->Options.Tolerance
         << ", CPU backend; each shortcut against the full model, in one run";
    return text.str();
  }

  void Measure(const ShortcutCase& shortcut, std::vector<EffectsRow>& rows) override
  {
    SolverSettings settings;
    settings.FrameBufferSize = this->Options.FrameBufferSize;
    settings.ConvergenceTolerance = this->Options.Tolerance;
    SolverSettings full = settings;
    shortcut.FullModel(full);
    EffectsRow row;
    row.Case = &shortcut;
    const SolverResult with = TimedSolve(shortcut.TheMedium, settings, row.Seconds);
    const SolverResult without = TimedSolve(shortcut.TheMedium, full, row.FullModelSeconds);
    row.Sweeps = with.Iterations;
    row.FullModelSweeps = without.Iterations;
    row.Difference = MaximumRelativeError(with.IncidentRadiation, without.IncidentRadiation, 1e-6);
    rows.push_back(row);
  }

  std::vector<Column<EffectsRow>> Columns() const override
  {
    using Row = EffectsRow;
    return {
      { "shortcut", [](const Row& row) { return vtkVariant(row.Case->Name); } },
      { "scene", [](const Row& row) { return vtkVariant(row.Case->Scene); } },
      { "seconds", [](const Row& row) { return vtkVariant(row.Seconds); } },
      { "full_model_seconds", [](const Row& row) { return vtkVariant(row.FullModelSeconds); } },
      { "speedup", [](const Row& row) { return vtkVariant(row.FullModelSeconds / row.Seconds); } },
      { "sweeps", [](const Row& row) { return vtkVariant(row.Sweeps); } },
      { "full_model_sweeps", [](const Row& row) { return vtkVariant(row.FullModelSweeps); } },
      { "largest_relative_difference_g",
        [](const Row& row) { return vtkVariant(row.Difference); } },
    };
  }

  Plot Draw(const std::vector<EffectsRow>& rows) const override
  {
    Plot plot("Seconds with each shortcut and with the full model",
      "shortcut (1 gray, 2 receivers, 3 one pass, 4 thin voxels, 5 phase)", "seconds",
      Plot::Axes::Linear);
    plot.Series = { { "shortcut", {}, {}, true }, { "full model", {}, {}, true } };
    for (std::size_t c = 0; c < rows.size(); ++c)
    {
      plot.Series[0].X.push_back(static_cast<double>(c + 1));
      plot.Series[0].Y.push_back(rows[c].Seconds);
      plot.Series[1].X.push_back(static_cast<double>(c + 1));
      plot.Series[1].Y.push_back(rows[c].FullModelSeconds);
    }
    return plot;
  }
};
} // namespace

void AddEffectsStudy(CLI::App& program)
{
  auto options = std::make_shared<EffectsOptions>();
  CLI::App* command = AddStudy<EffectsStudy>(program, "effects",
    "Each shortcut of the effects analysis against the full model, on a scene that allows it.",
    options, options->Report);
  cli::AddOption(*command, "--size", options->Size, "voxels along each axis")
    ->check(cli::Between(2, limits::MaximumSceneSize));
  AddFrameBufferOption(*command, "--framebuffer", options->FrameBufferSize, "R");
  AddToleranceOption(*command, options->Tolerance);
}

} // namespace bench
} // namespace globalcube
