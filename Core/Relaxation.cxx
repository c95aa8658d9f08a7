// SPDX-License-Identifier: BSD-3-Clause
#include "Relaxation.h"

#include "DiffusionPreconditioner.h"
#include "Effects.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace globalcube
{
namespace
{
using Clock = std::chrono::steady_clock;

/// Largest relative updates above this are light reaching faces for the first time.
constexpr double SpreadingUpdate = 0.9;

double Dot(const std::vector<double>& a, const std::vector<double>& b)
{
  double sum = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n)
  {
    sum += a[n] * b[n];
  }
  return sum;
}
double Norm(const std::vector<double>& a)
{
  return std::sqrt(Dot(a, a));
}
void Scale(std::vector<double>& a, double factor)
{
  for (double& value : a)
  {
    value *= factor;
  }
}
void Axpy(double alpha, const std::vector<double>& x, std::vector<double>& y)
{
  for (std::size_t n = 0; n < x.size(); ++n)
  {
    y[n] += alpha * x[n];
  }
}

/// The row of the Jacobi sweep from the GMRES iterate @p from to @p swept: its change is the
/// relative residual of the iterate (the G of the sweep before belong to a basis vector).
void MarkCycleStart(
  const std::vector<float>& from, const std::vector<float>& swept, RelaxationStep& row)
{
  double change = 0.0;
  double norm = 0.0;
  for (std::size_t n = 0; n < swept.size(); ++n)
  {
    const double difference = static_cast<double>(swept[n]) - from[n];
    change += difference * difference;
    norm += static_cast<double>(swept[n]) * swept[n];
  }
  row.Type = RelaxationStep::Kind::Jacobi;
  row.Change = norm > 0.0 ? std::sqrt(change / norm) : 0.0;
}
} // namespace

Relaxation::Relaxation(SweepOperator& sweep, std::vector<float> emission,
  const SolverSettings& settings, const Progress& progress, const RelaxationStep& row,
  int firstStep)
  : Operator(sweep)
  , Emission(std::move(emission))
  , Settings(settings)
  , Reporting(progress)
  , FirstSweep(progress.Plan.GetStepsDone(progress.Phase))
  , Row(row)
  , FirstStep(firstStep)
  , Contraction(progress.Contraction)
{
}

double Relaxation::ExpectContraction(const SolverSettings& settings, const Medium& medium)
{
  const double albedo = std::min(1.0, AnalyseEffects(medium).LargestAlbedo);
  return Choose(settings) == Method::Jacobi ? albedo : std::min(albedo, AutoContraction);
}

double Relaxation::ExpectSweeps(double update, double tolerance, double contraction)
{
  if (!(update >= tolerance))
  {
    return 0.0;
  }
  if (!(contraction > 0.0))
  {
    return 1.0;
  }
  if (contraction >= 1.0)
  {
    return INFINITY;
  }
  return std::floor(std::log(tolerance / update) / std::log(contraction)) + 1.0;
}

double Relaxation::ExpectRelaxationSweeps(const SolverSettings& settings, double contraction)
{
  return std::min<double>(settings.MaximumIterations,
    1.0 + ExpectSweeps(1.0, settings.ConvergenceTolerance, contraction));
}

Relaxation::Method Relaxation::Choose(const SolverSettings& settings)
{
  switch (settings.Acceleration)
  {
    case SolverSettings::AccelerationType::Jacobi:
      return Method::Jacobi;
    case SolverSettings::AccelerationType::Krylov:
    case SolverSettings::AccelerationType::Diffusion:
      return Method::Gmres;
    default:
      return Method::JacobiThenGmres;
  }
}

bool Relaxation::UsesDiffusion(const SolverSettings& settings)
{
  return settings.Acceleration == SolverSettings::AccelerationType::Diffusion ||
    settings.Acceleration == SolverSettings::AccelerationType::Auto;
}

bool Relaxation::Run(std::vector<float> faces, Method method)
{
  this->Operator.LoadFaces(faces);
  if (method == Method::Jacobi)
  {
    return this->Jacobi();
  }
  if (method == Method::JacobiThenGmres)
  {
    if (!this->Jacobi(true))
    {
      return false;
    }
    if (!this->SwitchToGmres)
    {
      return true;
    }
    this->Operator.StoreFaces(faces);
  }
  this->RanGmres = true;
  this->SweepKind = RelaxationStep::Kind::Krylov;
  return this->Gmres(faces);
}

/**
 * One gather of every receiver from the loaded faces (the operator's output faces are then
 * Q e + K faces). Returns false when aborted; @p maxUpdate is the largest relative change of a
 * face.
 */
bool Relaxation::Sweep(double& maxUpdate)
{
  const Clock::time_point sweepStart = Clock::now();
  const int done = static_cast<int>(this->Steps.size());
  ProgressPlan& plan = this->Reporting.Plan;
  const double sweep = this->FirstSweep + done;
  if (plan.GetSteps(this->Reporting.Phase) < sweep + 1.0)
  {
    plan.SetSteps(this->Reporting.Phase, sweep + 1.0); // a sweep the forecast did not expect
  }
  SweepTally tally;
  if (!this->Operator.Sweep(plan.ReportStep(this->Reporting.Phase, sweep), tally))
  {
    return false;
  }
  maxUpdate = tally.MaxUpdate;
  RelaxationStep row = this->Row;
  row.Step = this->FirstStep + done + 1;
  row.SetWork(tally);
  row.Seconds = std::chrono::duration<double>(Clock::now() - sweepStart).count();
  row.MaxUpdate = maxUpdate;
  row.Type = this->SweepKind;
  row.Change =
    this->SweepKind == RelaxationStep::Kind::Krylov ? NAN : tally.GetRelativeIncidentChange();
  this->Steps.push_back(row);
  return true;
}

/**
 * Geometric convergence: the sweeps still needed at the contraction of the update observed over
 * the last two sweeps (the ratios of consecutive ones oscillate; over the last one until there
 * are two), once light has reached every face (while it spreads, faces lit for the first time
 * change by 100%).
 */
void Relaxation::ForecastSweeps()
{
  const std::size_t done = this->Steps.size();
  const double update = this->Steps.back().MaxUpdate;
  for (int over = 2; over >= 1; --over)
  {
    const double before =
      done > static_cast<std::size_t>(over) ? this->Steps[done - 1 - over].MaxUpdate : INFINITY;
    if (before < SpreadingUpdate && update > 0.0 && update < before)
    {
      this->Contraction = std::pow(update / before, 1.0 / over);
      break;
    }
  }
  const double left =
    std::min(static_cast<double>(this->Settings.MaximumIterations) - static_cast<double>(done),
      ExpectSweeps(update, this->Reporting.Tolerance, this->Contraction));
  this->Reporting.Plan.SetSteps(this->Reporting.Phase, this->FirstSweep + done + left);
}

/// Jacobi sweeps from the loaded faces; the operator keeps the faces between them.
bool Relaxation::Jacobi(bool untilSlow)
{
  double previous = INFINITY;
  double beforePrevious = INFINITY;
  while (static_cast<int>(this->Steps.size()) < this->Settings.MaximumIterations)
  {
    if (!this->Sweep(this->Residual))
    {
      return false;
    }
    this->ForecastSweeps();
    // Judged over two sweeps (the ratios of consecutive ones oscillate) once light has reached
    // every face (while it spreads, faces lit for the first time change by 100%).
    const bool slow = untilSlow &&
      beforePrevious<SpreadingUpdate&& this->Residual> AutoContraction * AutoContraction *
        beforePrevious;
    beforePrevious = previous;
    previous = this->Residual;
    if (this->Residual < this->Settings.ConvergenceTolerance ||
      static_cast<int>(this->Steps.size()) >= this->Settings.MaximumIterations)
    {
      break;
    }
    if (slow)
    {
      this->SwitchToGmres = true;
      break;
    }
    this->Operator.ChainFaces();
  }
  return true;
}

/**
 * GMRES(m) on (I - K) S = Q e, where K is the linear part of a sweep (one sweep per Krylov
 * vector), right-preconditioned (flexible GMRES) where there is a preconditioner. Each cycle ends
 * with a Jacobi sweep from its solution: that sweep's largest relative update is the convergence
 * measure of the Jacobi path, and it leaves consistent outputs.
 */
bool Relaxation::Gmres(std::vector<float>& faces)
{
  const std::size_t size = faces.size();
  std::vector<double> x(faces.begin(), faces.end());
  if (this->Emission.empty())
  {
    double ignored = 0.0;
    this->Operator.LoadFaces(std::vector<float>(size, 0.0f));
    if (!this->Sweep(ignored))
    {
      return false;
    }
    this->ForecastSweeps();
    this->Operator.StoreFaces(this->Emission);
  }
  double sourceNorm = 0.0;
  for (float value : this->Emission)
  {
    sourceNorm += static_cast<double>(value) * value;
  }
  sourceNorm = std::sqrt(sourceNorm);
  const int m = std::max(1, this->Settings.KrylovDimension);
  std::vector<std::vector<double>> basis(m + 1, std::vector<double>(size));
  // Flexible GMRES: the preconditioned basis vectors z_j = M v_j (M varies: its diffusion solve
  // is inexact), which the solution is built from; without a preconditioner z_j = v_j.
  std::vector<std::vector<double>> preconditioned(this->Preconditioner ? m : 0);
  std::vector<float> argument(size);
  std::vector<float> swept(size);
  double innerTolerance = 0.1 * this->Settings.ConvergenceTolerance;
  double previous = INFINITY;
  int stagnantCycles = 0;
  for (;;)
  {
    // The Jacobi sweep from x: S = Q e + K x. Its change S - x is the residual b - (I - K) x.
    // The fixed point is non-negative; a GMRES iterate may dip below 0 at round-off, which the
    // sweep would carry into the outputs.
    std::transform(x.begin(), x.end(), argument.begin(),
      [](double value) { return static_cast<float>(std::max(0.0, value)); });
    this->Operator.LoadFaces(argument);
    if (!this->Sweep(this->Residual))
    {
      return false;
    }
    this->ForecastSweeps();
    this->Operator.StoreFaces(swept);
    MarkCycleStart(argument, swept, this->Steps.back());
    if (this->Residual < this->Settings.ConvergenceTolerance || sourceNorm == 0.0 ||
      static_cast<int>(this->Steps.size()) >= this->Settings.MaximumIterations)
    {
      return true;
    }
    // Near the single-precision floor of the sweep GMRES stops gaining; Jacobi sweeps from here
    // settle on the sweep's own fixed point.
    stagnantCycles = this->Residual > 0.5 * previous ? stagnantCycles + 1 : 0;
    previous = this->Residual;
    if (stagnantCycles >= 2)
    {
      this->Operator.ChainFaces();
      this->SweepKind = RelaxationStep::Kind::Jacobi;
      return this->Jacobi();
    }
    std::vector<double>& r = basis[0];
    for (std::size_t n = 0; n < size; ++n)
    {
      r[n] = swept[n] - x[n];
    }
    const double beta = Norm(r);
    if (!(beta > 0.0))
    {
      return true; // x is the exact fixed point of the sweep
    }
    Scale(r, 1.0 / beta);
    std::vector<std::vector<double>> H(m + 1, std::vector<double>(m, 0.0));
    std::vector<double> cs(m), sn(m), g(m + 1, 0.0);
    g[0] = beta;
    int j = 0;
    for (; j < m && static_cast<int>(this->Steps.size()) < this->Settings.MaximumIterations;)
    {
      // w = (I - K) z_j
      if (this->Preconditioner)
      {
        this->Preconditioner->Apply(basis[j], preconditioned[j]);
      }
      const std::vector<double>& z = this->Preconditioner ? preconditioned[j] : basis[j];
      std::copy(z.begin(), z.end(), argument.begin());
      std::vector<double>& w = basis[j + 1];
      if (!this->ApplyK(argument, swept, w))
      {
        return false;
      }
      for (std::size_t n = 0; n < size; ++n)
      {
        w[n] = static_cast<double>(argument[n]) - w[n];
      }
      for (int i = 0; i <= j; ++i) // modified Gram-Schmidt
      {
        H[i][j] = Dot(w, basis[i]);
        Axpy(-H[i][j], basis[i], w);
      }
      H[j + 1][j] = Norm(w);
      if (H[j + 1][j] > 0.0)
      {
        Scale(w, 1.0 / H[j + 1][j]);
      }
      for (int i = 0; i < j; ++i) // Givens rotations
      {
        const double t = cs[i] * H[i][j] + sn[i] * H[i + 1][j];
        H[i + 1][j] = -sn[i] * H[i][j] + cs[i] * H[i + 1][j];
        H[i][j] = t;
      }
      const double rho = std::hypot(H[j][j], H[j + 1][j]);
      cs[j] = rho > 0.0 ? H[j][j] / rho : 1.0;
      sn[j] = rho > 0.0 ? H[j + 1][j] / rho : 0.0;
      H[j][j] = rho;
      H[j + 1][j] = 0.0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      ++j;
      this->Steps.back().MaxUpdate = std::fabs(g[j]) / sourceNorm;
      this->ForecastSweeps();
      if (std::fabs(g[j]) < innerTolerance * sourceNorm || rho == 0.0)
      {
        break;
      }
    }
    // x += Z y with H y = g (upper triangular).
    std::vector<double> y(j, 0.0);
    for (int i = j - 1; i >= 0; --i)
    {
      double sum = g[i];
      for (int k = i + 1; k < j; ++k)
      {
        sum -= H[i][k] * y[k];
      }
      y[i] = H[i][i] != 0.0 ? sum / H[i][i] : 0.0;
    }
    for (int i = 0; i < j; ++i)
    {
      Axpy(y[i], this->Preconditioner ? preconditioned[i] : basis[i], x);
    }
    innerTolerance *= 0.1;
  }
}

/// out = K v: a sweep of v less its emission part Q e (@p swept receives the sweep).
bool Relaxation::ApplyK(
  const std::vector<float>& v, std::vector<float>& swept, std::vector<double>& out)
{
  double ignored = 0.0;
  this->Operator.LoadFaces(v);
  if (!this->Sweep(ignored))
  {
    return false;
  }
  this->Operator.StoreFaces(swept);
  for (std::size_t n = 0; n < out.size(); ++n)
  {
    out[n] = static_cast<double>(swept[n]) - this->Emission[n];
  }
  return true;
}

} // namespace globalcube
