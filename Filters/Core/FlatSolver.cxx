// SPDX-License-Identifier: BSD-3-Clause
#include "FlatSolver.h"

#include "CellModel.h"
#include "CubeTables.h"
#include "VoxelTraversal.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace globalcube
{
namespace
{
using Clock = std::chrono::steady_clock;

/// Per voxel and channel results of one sweep, written by the voxel's own receiver only, so that
/// the sums taken afterwards in voxel order are the same for any number of threads.
struct SweepOutputs
{
  std::vector<float> Faces;
  std::vector<float> Radiosity;
  std::vector<float> IncidentRadiation;
  std::vector<float> AbsorbedPowerDensity;
  std::vector<double> Emitted;
  std::vector<double> Absorbed;
  std::vector<double> Escaped;

  void Allocate(std::size_t voxels, int channels)
  {
    const std::size_t values = voxels * channels;
    this->Faces.assign(values * FaceCount, 0.0f);
    this->Radiosity.assign(values, 0.0f);
    this->IncidentRadiation.assign(values, 0.0f);
    this->AbsorbedPowerDensity.assign(values, 0.0f);
    this->Emitted.assign(values, 0.0);
    this->Absorbed.assign(values, 0.0);
    this->Escaped.assign(values, 0.0);
  }
};

/// Optical thickness (sigma_t times the smallest voxel edge) from which a voxel's faces are shaded
/// separately (1 - P_u is then above 2%).
constexpr float ThickOpticalSize = 0.05f;

/// Largest albedo from which Auto acceleration uses GMRES: below it Jacobi converges in a few
/// sweeps (the error shrinks by about the albedo per sweep).
constexpr float KrylovAlbedo = 0.5f;

/// One Jacobi sweep over a range of receivers: gather every pixel, then update the voxel.
template <int Channels>
class SweepFunctor
{
public:
  SweepFunctor(const Medium& medium, const CubeTables& tables, const CellModel& cell,
    const std::vector<PixelWalk>& walks, const float* previous, SweepOutputs& outputs)
    : TheMedium(medium)
    , Tables(tables)
    , Cell(cell)
    , Walks(walks)
    , Previous(previous)
    , Outputs(outputs)
  {
    const std::array<double, 3>& h = medium.GetSpacing();
    this->ThinSize = static_cast<float>(std::min(h[0], std::min(h[1], h[2])));
  }

  /// Which channels of a voxel are optically thick enough for its faces to be shaded separately.
  struct ThickChannels
  {
    bool Channel[Channels];
    bool Any;
  };
  void Initialize()
  {
    const std::size_t values =
      static_cast<std::size_t>(this->Tables.GetNumberOfPixels()) * Channels;
    this->Radiance.Local().assign(values, 0.0f);
    this->FaceRadiance.Local().assign(3 * values, 0.0f);
    this->Transmittance.Local().assign(values, 0.0f);
    this->MaxUpdate.Local() = 0.0;
    this->Steps.Local() = 0.0;
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    std::vector<float>& radiance = this->Radiance.Local();
    std::vector<float>& faceRadiance = this->FaceRadiance.Local();
    std::vector<float>& transmittance = this->Transmittance.Local();
    double& maxUpdate = this->MaxUpdate.Local();
    double& steps = this->Steps.Local();
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    const int pixels = this->Tables.GetNumberOfPixels();
    const double volume = this->TheMedium.GetVoxelVolume();
    RayResult<Channels> ray;
    CellUpdate update;
    for (vtkIdType p = begin; p < end; ++p)
    {
      const std::array<int, 3> ijk = { static_cast<int>(p % extent[0]),
        static_cast<int>((p / extent[0]) % extent[1]),
        static_cast<int>(p / (static_cast<vtkIdType>(extent[0]) * extent[1])) };
      long raySteps = 0;
      const ThickChannels thick = this->Thickness(p);
      for (int k = 0; k < pixels; ++k)
      {
        CompositeRay<Channels>(this->Tables, k, this->Walks[k], ijk, extent,
          static_cast<std::size_t>(p), this->TheMedium.Extinction.data(), this->Previous, ray);
        raySteps += ray.Steps;
        for (int c = 0; c < Channels; ++c)
        {
          radiance[k * Channels + c] = ray.Radiance[c];
          transmittance[k * Channels + c] = ray.Transmittance[c];
        }
        this->ShadeFaces(k, ijk, p, thick, ray, faceRadiance.data() + 3 * k * Channels, raySteps);
      }
      steps += static_cast<double>(raySteps);
      for (int c = 0; c < Channels; ++c)
      {
        const std::size_t n = static_cast<std::size_t>(p) * Channels + c;
        const CellMaterial material = { this->TheMedium.Extinction[n], this->TheMedium.Albedo[n],
          this->TheMedium.Emission[n], this->TheMedium.Anisotropy[n] };
        const float* previousFaces = this->Previous + p * FaceCount * Channels + c;
        CellModel::Gather gather;
        gather.Radiance = radiance.data() + c;
        gather.FaceRadiance = faceRadiance.data() + c;
        gather.BoundaryTransmittance = transmittance.data() + c;
        gather.PreviousFaces = previousFaces;
        gather.Stride = Channels;
        this->Cell.Update(material, gather, update);
        for (int f = 0; f < FaceCount; ++f)
        {
          const float value = static_cast<float>(update.Faces[f]);
          const float old = previousFaces[f * Channels];
          if (value > 0.0f)
          {
            maxUpdate = std::max(maxUpdate, std::fabs(static_cast<double>(value) - old) / value);
          }
          this->Outputs.Faces[(p * FaceCount + f) * Channels + c] = value;
        }
        this->Outputs.Radiosity[n] = static_cast<float>(update.MeanRadiance);
        this->Outputs.IncidentRadiation[n] = static_cast<float>(update.IncidentRadiation);
        this->Outputs.AbsorbedPowerDensity[n] = static_cast<float>(update.AbsorbedPower / volume);
        this->Outputs.Emitted[n] = update.EmittedPower;
        this->Outputs.Absorbed[n] = update.AbsorbedPower;
        this->Outputs.Escaped[n] = update.EscapedPower;
      }
    }
  }

  void Reduce()
  {
    this->SweepMaxUpdate = 0.0;
    this->SweepSteps = 0.0;
    // Thread-local values outlive one vtkSMPTools::For: take them and reset them for the next
    // batch.
    for (double& value : this->MaxUpdate)
    {
      this->SweepMaxUpdate = std::max(this->SweepMaxUpdate, value);
      value = 0.0;
    }
    for (double& value : this->Steps)
    {
      this->SweepSteps += value;
      value = 0.0;
    }
  }

  double SweepMaxUpdate = 0.0;
  double SweepSteps = 0.0;

private:
  /**
   * The light entering each face of the receiver that faces pixel k. The face the pixel's ray
   * leaves by sees what the ray gathered. Another face facing the pixel first sees its neighbour:
   * the light reaching it is what arrives at that neighbour's centre along the pixel (the
   * neighbour's own ray), through the neighbour's half chord, which shows the neighbour's face that
   * touches the receiver. A face on the grid's boundary receives nothing (vacuum). Only optically
   * thick receivers need this (ThickVoxel): a thin voxel collides light in its volume, where the
   * centre ray is the right sample, and the model weights the faces by 1 - P_u, which vanishes
   * there.
   */
  void ShadeFaces(int k, const std::array<int, 3>& ijk, vtkIdType p, const ThickChannels& thick,
    const RayResult<Channels>& ray, float* faceRadiance, long& steps) const
  {
    const CubePixel& pixel = this->Tables.GetPixel(k);
    const std::array<int, 3>& extent = this->TheMedium.GetExtent();
    const std::ptrdiff_t stride[3] = { 1, extent[0],
      static_cast<std::ptrdiff_t>(extent[0]) * extent[1] };
    for (int a = 0; a < 3; ++a)
    {
      float* slot = faceRadiance + a * Channels;
      const int side = pixel.Direction[a] > 0.0 ? 1 : -1;
      if (!thick.Any || (pixel.ExitMask & (1u << a)) || pixel.FaceShare[a] == 0.0)
      {
        std::copy(ray.Radiance, ray.Radiance + Channels, slot);
        continue;
      }
      std::array<int, 3> neighbour = ijk;
      neighbour[a] += side;
      if (neighbour[a] < 0 || neighbour[a] >= extent[a])
      {
        std::fill(slot, slot + Channels, 0.0f);
        continue;
      }
      const std::ptrdiff_t n = p + side * stride[a];
      RayResult<Channels> beyond;
      CompositeRay<Channels>(this->Tables, k, this->Walks[k], neighbour, extent,
        static_cast<std::size_t>(n), this->TheMedium.Extinction.data(), this->Previous, beyond);
      steps += beyond.Steps;
      const float* sigma = this->TheMedium.Extinction.data() + n * Channels;
      const float* shown = this->Previous + (n * FaceCount + pixel.SourceFace[a]) * Channels;
      const float halfChord = static_cast<float>(this->Tables.GetReceiverExit(k));
      for (int c = 0; c < Channels; ++c)
      {
        const float through = std::exp(-sigma[c] * halfChord);
        slot[c] = thick.Channel[c] ? shown[c] * (1.0f - through) + through * beyond.Radiance[c]
                                   : ray.Radiance[c];
      }
    }
  }

  ThickChannels Thickness(vtkIdType p) const
  {
    ThickChannels thick{};
    for (int c = 0; c < Channels; ++c)
    {
      thick.Channel[c] =
        this->TheMedium.Extinction[p * Channels + c] * this->ThinSize >= ThickOpticalSize;
      thick.Any = thick.Any || thick.Channel[c];
    }
    return thick;
  }

  const Medium& TheMedium;
  const CubeTables& Tables;
  const CellModel& Cell;
  const std::vector<PixelWalk>& Walks;
  const float* Previous;
  SweepOutputs& Outputs;
  float ThinSize = 0.0f; ///< the smallest voxel edge
  vtkSMPThreadLocal<std::vector<float>> Radiance;
  vtkSMPThreadLocal<std::vector<float>> FaceRadiance;
  vtkSMPThreadLocal<std::vector<float>> Transmittance;
  vtkSMPThreadLocal<double> MaxUpdate;
  vtkSMPThreadLocal<double> Steps;
};

/// The value of every face before any light is gathered: the voxel's own emission, Q e.
void InitialFaces(const Medium& medium, const CellModel& cell, std::vector<float>& faces)
{
  const int channels = medium.GetNumberOfChannels();
  const std::size_t values = medium.GetNumberOfVoxels() * channels;
  faces.assign(values * FaceCount, 0.0f);
  vtkSMPTools::For(0, static_cast<vtkIdType>(values),
    [&](vtkIdType begin, vtkIdType end)
    {
      CellUpdate update;
      for (vtkIdType n = begin; n < end; ++n)
      {
        if (medium.Emission[n] == 0.0f)
        {
          continue;
        }
        const CellMaterial material = { medium.Extinction[n], medium.Albedo[n], medium.Emission[n],
          medium.Anisotropy[n] };
        cell.Update(material, CellModel::Gather(), update);
        const vtkIdType voxel = n / channels;
        const int c = static_cast<int>(n % channels);
        for (int f = 0; f < FaceCount; ++f)
        {
          faces[(voxel * FaceCount + f) * channels + c] = static_cast<float>(update.Faces[f]);
        }
      }
    });
}

/// The relaxation of one medium: Jacobi sweeps, or GMRES with the sweep as its operator.
template <int Channels>
class Relaxation
{
public:
  Relaxation(const Medium& medium, const SolverSettings& settings,
    const FlatSolver::ProgressCallback& progress)
    : TheMedium(medium)
    , Settings(settings)
    , Progress(progress)
    , Tables(settings.FrameBufferSize, medium.GetSpacing(), medium.GetExtent())
    , Phase(Tables)
    , Cell(Tables, &Phase)
    , Voxels(static_cast<vtkIdType>(medium.GetNumberOfVoxels()))
    // Batches bound the time between progress reports and abort checks.
    , Batch(std::max<vtkIdType>(1, 262144 / Tables.GetNumberOfPixels()))
  {
    this->Phase.Prepare(medium.Anisotropy);
    for (const CubePixel& pixel : this->Tables.GetPixels())
    {
      this->Walks.push_back(MakePixelWalk(pixel, medium.GetExtent()));
    }
    this->Outputs.Allocate(medium.GetNumberOfVoxels(), Channels);
  }

  /// Run to convergence; false when aborted.
  bool Run(SolverResult& result)
  {
    const Clock::time_point start = Clock::now();
    std::vector<float> faces;
    InitialFaces(this->TheMedium, this->Cell, faces);
    this->Emission = faces;
    const bool finished = this->UseKrylov() ? this->Gmres(faces) : this->Jacobi(faces);
    if (!finished)
    {
      return false;
    }
    result.Channels = Channels;
    result.Faces = std::move(this->Outputs.Faces);
    result.Radiosity = std::move(this->Outputs.Radiosity);
    result.IncidentRadiation = std::move(this->Outputs.IncidentRadiation);
    result.AbsorbedPowerDensity = std::move(this->Outputs.AbsorbedPowerDensity);
    result.Steps = std::move(this->Steps);
    result.Iterations = static_cast<int>(result.Steps.size());
    result.Residual = this->Residual;
    result.Converged = this->Residual < this->Settings.ConvergenceTolerance;
    result.Accelerated = this->UseKrylov();
    result.EmittedPower.assign(Channels, 0.0);
    result.AbsorbedPower.assign(Channels, 0.0);
    result.EscapedPower.assign(Channels, 0.0);
    for (std::size_t n = 0; n < this->Outputs.Emitted.size(); ++n)
    {
      result.EmittedPower[n % Channels] += this->Outputs.Emitted[n];
      result.AbsorbedPower[n % Channels] += this->Outputs.Absorbed[n];
      result.EscapedPower[n % Channels] += this->Outputs.Escaped[n];
    }
    result.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return true;
  }

private:
  bool UseKrylov() const
  {
    switch (this->Settings.Acceleration)
    {
      case SolverSettings::AccelerationType::Jacobi:
        return false;
      case SolverSettings::AccelerationType::Krylov:
        return true;
      default:
        return *std::max_element(this->TheMedium.Albedo.begin(), this->TheMedium.Albedo.end()) >=
          KrylovAlbedo;
    }
  }

  /**
   * One gather of every receiver from @p faces into Outputs (Outputs.Faces = Q e + K faces).
   * Returns false when aborted; @p maxUpdate is the largest relative change of a face.
   */
  bool Sweep(const float* faces, double& maxUpdate)
  {
    const Clock::time_point sweepStart = Clock::now();
    SweepFunctor<Channels> functor(
      this->TheMedium, this->Tables, this->Cell, this->Walks, faces, this->Outputs);
    double steps = 0.0;
    maxUpdate = 0.0;
    const int done = static_cast<int>(this->Steps.size());
    for (vtkIdType begin = 0; begin < this->Voxels; begin += this->Batch)
    {
      const vtkIdType end = std::min(this->Voxels, begin + this->Batch);
      vtkSMPTools::For(begin, end, functor);
      steps += functor.SweepSteps;
      maxUpdate = std::max(maxUpdate, functor.SweepMaxUpdate);
      const double fraction =
        (done + static_cast<double>(end) / this->Voxels) / this->ExpectedSweeps;
      if (this->Progress && !this->Progress(std::min(0.99, fraction)))
      {
        return false;
      }
    }
    RelaxationStep row;
    row.Step = done + 1;
    row.Elements = static_cast<std::size_t>(this->Voxels);
    row.Rays = static_cast<std::size_t>(this->Voxels) * this->Tables.GetNumberOfPixels();
    row.VoxelSteps = steps;
    row.Seconds = std::chrono::duration<double>(Clock::now() - sweepStart).count();
    row.MaxUpdate = maxUpdate;
    this->Steps.push_back(row);
    return true;
  }

  /// Geometric convergence: extrapolate the sweeps still needed from the last two residuals.
  void EstimateSweeps(double previous, double current)
  {
    const double tolerance = this->Settings.ConvergenceTolerance;
    const int done = static_cast<int>(this->Steps.size());
    if (std::isfinite(previous) && current > 0.0 && current < previous)
    {
      const double left = std::log(tolerance / current) / std::log(current / previous);
      this->ExpectedSweeps =
        std::min<double>(this->Settings.MaximumIterations, done + std::max(0.0, left) + 1.0);
    }
    else
    {
      this->ExpectedSweeps = std::max<double>(this->ExpectedSweeps, done + 1);
    }
  }

  bool Jacobi(std::vector<float>& faces)
  {
    double previous = INFINITY;
    while (static_cast<int>(this->Steps.size()) < this->Settings.MaximumIterations)
    {
      if (!this->Sweep(faces.data(), this->Residual))
      {
        return false;
      }
      faces = this->Outputs.Faces;
      this->EstimateSweeps(previous, this->Residual);
      previous = this->Residual;
      if (this->Residual < this->Settings.ConvergenceTolerance)
      {
        break;
      }
    }
    return true;
  }

  /**
   * GMRES(m) on (I - K) S = Q e, where K is the linear part of a sweep (one sweep per Krylov
   * vector). Each cycle ends with a Jacobi sweep from its solution: that sweep's largest relative
   * update is the convergence measure of the Jacobi path, and it leaves consistent outputs.
   */
  bool Gmres(std::vector<float>& faces)
  {
    const std::size_t size = faces.size();
    std::vector<double> x(faces.begin(), faces.end()); // start from b = Q e
    const double sourceNorm = Norm(x);
    const int m = std::max(1, this->Settings.KrylovDimension);
    std::vector<std::vector<double>> basis(m + 1, std::vector<double>(size));
    std::vector<float> argument(size);
    double innerTolerance = 0.1 * this->Settings.ConvergenceTolerance;
    double previous = INFINITY;
    int stagnantCycles = 0;
    for (;;)
    {
      // The Jacobi sweep from x: S = Q e + K x. Its change S - x is the residual b - (I - K) x.
      std::copy(x.begin(), x.end(), argument.begin());
      if (!this->Sweep(argument.data(), this->Residual))
      {
        return false;
      }
      this->EstimateSweeps(previous, this->Residual);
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
        faces = this->Outputs.Faces;
        return this->Jacobi(faces);
      }
      std::vector<double>& r = basis[0];
      for (std::size_t n = 0; n < size; ++n)
      {
        r[n] = this->Outputs.Faces[n] - x[n];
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
        // w = (I - K) v_j
        std::copy(basis[j].begin(), basis[j].end(), argument.begin());
        std::vector<double>& w = basis[j + 1];
        if (!this->ApplyK(argument, w))
        {
          return false;
        }
        for (std::size_t n = 0; n < size; ++n)
        {
          w[n] = basis[j][n] - w[n];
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
        if (std::fabs(g[j]) < innerTolerance * sourceNorm || rho == 0.0)
        {
          break;
        }
      }
      // x += V y with H y = g (upper triangular).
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
        Axpy(y[i], basis[i], x);
      }
      innerTolerance *= 0.1;
    }
  }

  /// out = K v: a sweep of v less its emission part Q e.
  bool ApplyK(const std::vector<float>& v, std::vector<double>& out)
  {
    double ignored = 0.0;
    if (!this->Sweep(v.data(), ignored))
    {
      return false;
    }
    for (std::size_t n = 0; n < out.size(); ++n)
    {
      out[n] = static_cast<double>(this->Outputs.Faces[n]) - this->Emission[n];
    }
    return true;
  }

  static double Dot(const std::vector<double>& a, const std::vector<double>& b)
  {
    double sum = 0.0;
    for (std::size_t n = 0; n < a.size(); ++n)
    {
      sum += a[n] * b[n];
    }
    return sum;
  }
  static double Norm(const std::vector<double>& a) { return std::sqrt(Dot(a, a)); }
  static void Scale(std::vector<double>& a, double factor)
  {
    for (double& value : a)
    {
      value *= factor;
    }
  }
  static void Axpy(double alpha, const std::vector<double>& x, std::vector<double>& y)
  {
    for (std::size_t n = 0; n < x.size(); ++n)
    {
      y[n] += alpha * x[n];
    }
  }

  const Medium& TheMedium;
  const SolverSettings& Settings;
  const FlatSolver::ProgressCallback& Progress;
  const CubeTables Tables;
  PhaseTables Phase;
  const CellModel Cell;
  std::vector<PixelWalk> Walks;
  const vtkIdType Voxels;
  const vtkIdType Batch;
  SweepOutputs Outputs;
  std::vector<float> Emission; ///< Q e per face, for ApplyK
  std::vector<RelaxationStep> Steps;
  double Residual = INFINITY;
  double ExpectedSweeps = 1.0;
};
} // namespace

FlatSolver::FlatSolver(const Medium& medium, const SolverSettings& settings)
  : TheMedium(medium)
  , Settings(settings)
{
}

bool FlatSolver::Solve(SolverResult& result, const ProgressCallback& progress) const
{
  bool finished = false;
  SolverResult computed;
  // ParaView's VTK defaults to the Sequential SMP backend; the relaxation needs every core.
  const vtkSMPTools::Config threads(this->Settings.NumberOfThreads, "STDThread", false);
  vtkSMPTools::LocalScope(threads,
    [&]()
    {
      if (this->TheMedium.GetNumberOfChannels() == 3)
      {
        finished = Relaxation<3>(this->TheMedium, this->Settings, progress).Run(computed);
      }
      else
      {
        finished = Relaxation<1>(this->TheMedium, this->Settings, progress).Run(computed);
      }
    });
  if (finished)
  {
    result = std::move(computed);
  }
  return finished;
}

std::size_t FlatSolver::EstimateMemory(const Medium& medium, const SolverSettings& settings)
{
  const std::size_t values = medium.GetNumberOfVoxels() * medium.GetNumberOfChannels();
  const std::size_t pixels =
    6 * static_cast<std::size_t>(settings.FrameBufferSize) * settings.FrameBufferSize;
  const std::array<int, 3>& e = medium.GetExtent();
  const std::size_t templateSteps = pixels * (e[0] + e[1] + e[2]);
  const std::size_t threads = 64; // generous bound on the per-thread gather buffers
  const std::size_t krylov = static_cast<std::size_t>(settings.KrylovDimension + 3) * FaceCount *
    sizeof(double); // GMRES basis and solution
  return values *
    (3 * sizeof(float)                         // the medium
      + krylov + 2 * FaceCount * sizeof(float) // previous and new faces
      + 3 * sizeof(float)                      // radiosity, G, absorbed density
      + 3 * sizeof(double))                    // per-voxel energy tallies
    + templateSteps * sizeof(TraversalStep) + pixels * (sizeof(CubePixel) + sizeof(PixelWalk)) +
    threads * pixels * medium.GetNumberOfChannels() * 5 * sizeof(float);
}

} // namespace globalcube
