// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube-bench albedo`: the acceleration at high albedo. A homogeneous box of --size^3 voxels
 * of optical thickness 1 each (the scattering-cube scene with beta = --size), Source (1 - a)/pi so
 * that the interior tends to S = e / (1 - a) = 1/pi, solved for each albedo to --tolerance with
 * each of --methods (Jacobi sweeps, GMRES, GMRES preconditioned by diffusion, Auto): a row each
 * with its sweeps, seconds, the difference of its answer to the first method's and the centre's S
 * against the interior limit. R defaults to 2: the sweep counts are the operator's, and Jacobi's
 * hundreds of sweeps at albedo near 1 stay affordable.
 */
#include "Studies.h"

#include "Measures.h"
#include "Study.h"
#include "StudyOptions.h"

#include "CommandLine.h"

#include "SceneLibrary.h"

#include <cmath>
#include <memory>
#include <sstream>

namespace globalcube
{
namespace bench
{
namespace
{
struct AlbedoOptions
{
  int Size = 48;
  std::vector<double> Albedos = { 0.5, 0.9, 0.99, 0.999 };
  int FrameBufferSize = 2;
  std::vector<Acceleration> Methods = { Acceleration::Jacobi, Acceleration::Krylov,
    Acceleration::Diffusion, Acceleration::Auto };
  double Tolerance = 1e-6;
  int MaximumIterations = 2000;
  ReportFiles Report;
};

struct AlbedoSetting
{
  double Albedo = 0.0;
  Acceleration Method = Acceleration::Auto;
  bool First = false; ///< the first method of its albedo, which the others are compared with
};

struct AlbedoRow
{
  AlbedoSetting Setting;
  int Sweeps = 0;
  double Seconds = 0.0;
  bool Converged = false;
  double Residual = 0.0;
  double DifferenceToFirst = 0.0;
  double CentreOverLimit = 0.0;
};

class AlbedoStudy : public Study<AlbedoOptions, AlbedoSetting, AlbedoRow>
{
public:
  using Study::Study;

  std::vector<AlbedoSetting> Plan() override
  {
    std::vector<AlbedoSetting> plan;
    for (double albedo : this->Options.Albedos)
    {
      for (Acceleration method : this->Options.Methods)
      {
        plan.push_back({ albedo, method, plan.empty() || plan.back().Albedo != albedo });
      }
    }
    return plan;
  }

  std::string Describe() const override
  {
    const int size = this->Options.Size;
    std::ostringstream text;
    text << "bench albedo: homogeneous box " << size << "^3, optical thickness 1 per voxel ("
         << size << " across), R = " << this->Options.FrameBufferSize << ", tolerance "
         << this->Options.Tolerance << ", at most " << this->Options.MaximumIterations
         << " sweeps, CPU backend";
    return text.str();
  }

  void Measure(const AlbedoSetting& setting, std::vector<AlbedoRow>& rows) override
  {
    const int size = this->Options.Size;
    if (setting.First)
    {
      this->TheMedium = ToMedium(SceneLibrary::Make("scattering-cube", size,
        { { "beta", static_cast<double>(size) }, { "albedo", setting.Albedo } }));
    }
    SolverSettings settings;
    settings.FrameBufferSize = this->Options.FrameBufferSize;
    settings.ConvergenceTolerance = this->Options.Tolerance;
    settings.MaximumIterations = this->Options.MaximumIterations;
    settings.Acceleration = setting.Method;
    AlbedoRow row;
    row.Setting = setting;
    SolverResult result = TimedSolve(this->TheMedium, settings, row.Seconds);
    row.Sweeps = result.Iterations;
    row.Converged = result.Converged;
    row.Residual = result.Residual;
    row.CentreOverLimit =
      result.Radiosity[this->TheMedium.Index(size / 2, size / 2, size / 2)] * M_PI;
    if (setting.First)
    {
      this->First = std::move(result);
    }
    else
    {
      row.DifferenceToFirst = RelativeError(result.Radiosity, this->First.Radiosity);
    }
    rows.push_back(row);
  }

  std::vector<Column<AlbedoRow>> Columns() const override
  {
    using Row = AlbedoRow;
    return {
      { "albedo", [](const Row& row) { return vtkVariant(row.Setting.Albedo); } },
      { "method", [](const Row& row) { return vtkVariant(GetChoiceToken(row.Setting.Method)); } },
      { "sweeps", [](const Row& row) { return vtkVariant(row.Sweeps); } },
      { "seconds", [](const Row& row) { return vtkVariant(row.Seconds); } },
      { "converged", [](const Row& row) { return vtkVariant(row.Converged ? 1 : 0); } },
      { "residual", [](const Row& row) { return vtkVariant(row.Residual); } },
      { "difference_to_first_method",
        [](const Row& row) { return vtkVariant(row.DifferenceToFirst); } },
      { "centre_over_limit", [](const Row& row) { return vtkVariant(row.CentreOverLimit); } },
    };
  }

  Plot Draw(const std::vector<AlbedoRow>& rows) const override
  {
    Plot plot(
      "Sweeps to the tolerance against the albedo", "1 - albedo", "sweeps", Plot::Axes::LogLog);
    for (Acceleration method : this->Options.Methods)
    {
      plot.Series.push_back({ GetChoiceToken(method), {}, {} });
      for (const AlbedoRow& row : rows)
      {
        if (row.Setting.Method == method)
        {
          plot.Series.back().X.push_back(1.0 - row.Setting.Albedo);
          plot.Series.back().Y.push_back(row.Sweeps);
        }
      }
    }
    return plot;
  }

private:
  Medium TheMedium;
  SolverResult First;
};
} // namespace

void AddAlbedoStudy(CLI::App& program)
{
  auto options = std::make_shared<AlbedoOptions>();
  CLI::App* command = AddStudy<AlbedoStudy>(program, "albedo",
    "The acceleration at high albedo: each method's sweeps to the tolerance in a thick box.",
    options, options->Report);
  cli::AddOption(
    *command, "--size", options->Size, "voxels along each axis, one mean free path each")
    ->check(cli::Between(1, limits::MaximumSceneSize));
  cli::AddOption(*command, "--albedos", options->Albedos,
    "the albedos, below 1 (an albedo of 1 has no interior limit)")
    ->check(cli::Interval('[', 0, 1, ')'));
  cli::AddChoiceListOption(*command, "--methods", options->Methods, "the relaxation methods");
  AddFrameBufferOption(*command, "--framebuffer", options->FrameBufferSize, "R");
  AddToleranceOption(*command, options->Tolerance);
  cli::AddOption(*command, "--max-iterations", options->MaximumIterations, "sweeps at most")
    ->check(cli::AtLeast(1));
}

} // namespace bench
} // namespace globalcube
