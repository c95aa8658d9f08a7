// SPDX-License-Identifier: BSD-3-Clause
/**
 * `globalcube bench albedo`: the acceleration at high albedo (DESIGN.md §5). A homogeneous box of
 * --size^3 voxels of optical thickness 1 each (opacity per voxel 1 - e^-1), Source (1 - a)/pi so
 * that the interior tends to S = e / (1 - a) = 1/pi, solved for each albedo to --tolerance with
 * each of --methods (Jacobi sweeps, GMRES, GMRES preconditioned by diffusion, Auto); sweeps,
 * seconds, the difference of each answer to the first method's and the centre's S against the
 * interior limit, in one run. R defaults to 2: the sweep counts are the operator's, and Jacobi's
 * hundreds of sweeps at albedo near 1 stay affordable.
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
  const long long frameBufferSize = options.Integer("--framebuffer", 2);
  const long long iterations = options.Integer("--max-iterations", 2000);
  const double tolerance = options.Number("--tolerance", 1e-6);
  if (size < 1 || size > 1024 || frameBufferSize < 1 || frameBufferSize > 1024 || iterations < 1 ||
    !(tolerance > 0.0 && tolerance < 1.0))
  {
    throw UsageError("need 1 <= --size, --framebuffer <= 1024, --max-iterations >= 1 and "
                     "--tolerance in (0, 1)");
  }
  const std::vector<double> albedos = ParseNumbers(options, "--albedos", "0.5,0.9,0.99,0.999");
  const auto methods = ParseAccelerations(options, "jacobi,krylov,diffusion,auto");
  std::printf("bench albedo: homogeneous box %lld^3, optical thickness 1 per voxel (%lld across), "
              "R = %lld, tolerance %g, at most %lld sweeps, CPU backend\n",
    size, size, frameBufferSize, tolerance, iterations);
  std::printf("%8s %10s %8s %10s %10s %12s %16s %18s\n", "albedo", "method", "sweeps", "seconds",
    "converged", "residual", "vs first method", "centre S / limit");
  std::ostringstream csv;
  csv << "albedo,method,sweeps,seconds,converged,residual,difference_to_first_method,"
         "centre_over_limit\n";
  Plot plot;
  plot.Title = "Sweeps to the tolerance against the albedo";
  plot.XLabel = "1 - albedo";
  plot.YLabel = "sweeps";
  plot.LogX = true;
  plot.LogY = true;
  for (const auto& method : methods)
  {
    plot.Series.push_back({ method.first, {}, {} });
  }
  for (double albedo : albedos)
  {
    if (!(albedo < 1.0))
    {
      throw UsageError("--albedos must be below 1 (an albedo of 1 has no interior limit)");
    }
    const Medium medium = ToMedium(SceneLibrary::Make("scattering-cube", static_cast<int>(size),
      { { "beta", static_cast<double>(size) }, { "albedo", albedo } }));
    const std::size_t centre = medium.Index(
      static_cast<int>(size / 2), static_cast<int>(size / 2), static_cast<int>(size / 2));
    SolverResult first;
    for (std::size_t n = 0; n < methods.size(); ++n)
    {
      SolverSettings settings;
      settings.FrameBufferSize = static_cast<int>(frameBufferSize);
      settings.ConvergenceTolerance = tolerance;
      settings.MaximumIterations = static_cast<int>(iterations);
      settings.Acceleration = methods[n].second;
      double seconds = 0.0;
      SolverResult result = TimedSolve(medium, settings, seconds);
      const double difference = n > 0 ? RelativeError(result.Radiosity, first.Radiosity) : 0.0;
      const double limit = result.Radiosity[centre] * M_PI;
      std::printf("%8g %10s %8d %10.2f %10s %12.3g %16.3g %18.6f\n", albedo,
        methods[n].first.c_str(), result.Iterations, seconds, result.Converged ? "yes" : "no",
        result.Residual, difference, limit);
      std::fflush(stdout);
      csv << albedo << "," << methods[n].first << "," << result.Iterations << "," << seconds << ","
          << (result.Converged ? 1 : 0) << "," << result.Residual << "," << difference << ","
          << limit << "\n";
      plot.Series[n].X.push_back(1.0 - albedo);
      plot.Series[n].Y.push_back(result.Iterations);
      if (n == 0)
      {
        first = std::move(result);
      }
    }
  }
  WriteStudy(options, "albedo", csv.str(), plot);
  return 0;
}

} // namespace cli
} // namespace globalcube
