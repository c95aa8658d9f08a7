// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube bench albedo`: the acceleration at high albedo (DESIGN.md §5). A homogeneous box of
 * --size^3 voxels of optical thickness 1 each (opacity per voxel 1 - e^-1), Source (1 - a)/pi so
 * that the interior tends to S = e / (1 - a) = 1/pi, solved for each albedo to --tolerance with
 * Jacobi sweeps and with GMRES; iterations, seconds, the difference between the two answers and
 * the centre's S against the interior limit, in one run.
 */
#include "Studies.h"

#include "CommandLine.h"
#include "Plot.h"

#include "SceneLibrary.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace globalcube
{
namespace cli
{

int BenchAlbedo(const Options& options)
{
  const long long size = options.Integer("--size", 48);
  const long long frameBufferSize = options.Integer("--framebuffer", 4);
  const long long iterations = options.Integer("--max-iterations", 2000);
  const double tolerance = options.Number("--tolerance", 1e-6);
  if (size < 1 || size > 1024 || frameBufferSize < 1 || frameBufferSize > 1024 || iterations < 1 ||
    !(tolerance > 0.0 && tolerance < 1.0))
  {
    throw UsageError("need 1 <= --size, --framebuffer <= 1024, --max-iterations >= 1 and "
                     "--tolerance in (0, 1)");
  }
  const std::vector<double> albedos = ParseNumbers(options, "--albedos", "0.5,0.9,0.99,0.999");
  std::printf("bench albedo: homogeneous box %lld^3, optical thickness 1 per voxel (%lld across), "
              "R = %lld, tolerance %g, at most %lld sweeps, CPU backend\n",
    size, size, frameBufferSize, tolerance, iterations);
  std::printf("%8s %10s %8s %10s %10s %14s %18s\n", "albedo", "method", "sweeps", "seconds",
    "converged", "vs Jacobi", "centre S / limit");
  std::ostringstream csv;
  csv << "albedo,method,sweeps,seconds,converged,difference_to_jacobi,centre_over_limit\n";
  Plot plot;
  plot.Title = "Sweeps to the tolerance against the albedo";
  plot.XLabel = "1 - albedo";
  plot.YLabel = "sweeps";
  plot.LogX = true;
  plot.LogY = true;
  plot.Series = { { "Jacobi", {}, {} }, { "GMRES", {}, {} } };
  for (double albedo : albedos)
  {
    if (!(albedo < 1.0))
    {
      throw UsageError("--albedos must be below 1 (an albedo of 1 has no interior limit)");
    }
    const Medium medium = ToMedium(SceneLibrary::Make("scattering-cube", static_cast<int>(size),
      { { "beta", static_cast<double>(size) }, { "albedo", albedo } }));
    const std::size_t centre = medium.Index(static_cast<int>(size / 2), static_cast<int>(size / 2),
      static_cast<int>(size / 2));
    SolverResult jacobi;
    for (const auto method : { SolverSettings::AccelerationType::Jacobi,
           SolverSettings::AccelerationType::Krylov })
    {
      SolverSettings settings;
      settings.FrameBufferSize = static_cast<int>(frameBufferSize);
      settings.ConvergenceTolerance = tolerance;
      settings.MaximumIterations = static_cast<int>(iterations);
      settings.Acceleration = method;
      double seconds = 0.0;
      SolverResult result = TimedSolve(medium, settings, seconds);
      const bool krylov = method == SolverSettings::AccelerationType::Krylov;
      const double difference =
        krylov ? RelativeError(result.Radiosity, jacobi.Radiosity) : 0.0;
      const double limit = result.Radiosity[centre] * M_PI;
      std::printf("%8g %10s %8d %10.2f %10s %14.3g %18.6f\n", albedo, krylov ? "GMRES" : "Jacobi",
        result.Iterations, seconds, result.Converged ? "yes" : "no", difference, limit);
      std::fflush(stdout);
      csv << albedo << "," << (krylov ? "gmres" : "jacobi") << "," << result.Iterations << ","
          << seconds << "," << (result.Converged ? 1 : 0) << "," << difference << "," << limit
          << "\n";
      plot.Series[krylov ? 1 : 0].X.push_back(1.0 - albedo);
      plot.Series[krylov ? 1 : 0].Y.push_back(result.Iterations);
      if (!krylov)
      {
        jacobi = std::move(result);
      }
    }
  }
  WriteStudy(options, "albedo", csv.str(), plot);
  return 0;
}

} // namespace cli
} // namespace globalcube
