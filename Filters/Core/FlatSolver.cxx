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

/// Per voxel and channel results of one sweep, written by the voxel's own receiver only, so that the
/// sums taken afterwards in voxel order are the same for any number of threads.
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

  void Initialize()
  {
    const std::size_t values = static_cast<std::size_t>(this->Tables.GetNumberOfPixels()) * Channels;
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
      const bool thick = this->ThickVoxel(p);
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
          this->TheMedium.Emission[n] };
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
    // Thread-local values outlive one vtkSMPTools::For: take them and reset them for the next batch.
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
   * The light entering each face of the receiver that faces pixel k. The face the pixel's ray leaves
   * by sees what the ray gathered. Another face facing the pixel first sees its neighbour: the
   * light reaching it is what arrives at that neighbour's centre along the pixel (the neighbour's
   * own ray), through the neighbour's half chord, which shows the neighbour's face that touches the
   * receiver. A face on the grid's boundary receives nothing (vacuum). Only optically thick
   * receivers need this (ThickVoxel): a thin voxel collides light in its volume, where the centre
   * ray is the right sample, and the model weights the faces by 1 - P_u, which vanishes there.
   */
  void ShadeFaces(int k, const std::array<int, 3>& ijk, vtkIdType p, bool thick,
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
      if (!thick || (pixel.ExitMask & (1u << a)) || pixel.FaceShare[a] == 0.0)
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
        slot[c] = shown[c] * (1.0f - through) + through * beyond.Radiance[c];
      }
    }
  }

  /// Whether a voxel is optically thick enough in some channel for its faces to differ.
  bool ThickVoxel(vtkIdType p) const
  {
    for (int c = 0; c < Channels; ++c)
    {
      if (this->TheMedium.Extinction[p * Channels + c] * this->ThinSize >= ThickOpticalSize)
      {
        return true;
      }
    }
    return false;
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
  vtkSMPTools::For(0, static_cast<vtkIdType>(values), [&](vtkIdType begin, vtkIdType end) {
    CellUpdate update;
    for (vtkIdType n = begin; n < end; ++n)
    {
      if (medium.Emission[n] == 0.0f)
      {
        continue;
      }
      const CellMaterial material = { medium.Extinction[n], medium.Albedo[n], medium.Emission[n] };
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

template <int Channels>
bool Relax(const Medium& medium, const SolverSettings& settings, SolverResult& result,
  const FlatSolver::ProgressCallback& progress)
{
  const Clock::time_point start = Clock::now();
  const std::array<int, 3>& extent = medium.GetExtent();
  const CubeTables tables(settings.FrameBufferSize, medium.GetSpacing(), extent);
  const CellModel cell(tables);
  std::vector<PixelWalk> walks;
  for (const CubePixel& pixel : tables.GetPixels())
  {
    walks.push_back(MakePixelWalk(pixel, extent));
  }
  const vtkIdType voxels = static_cast<vtkIdType>(medium.GetNumberOfVoxels());
  // Batches bound the time between progress reports and abort checks.
  const vtkIdType batch = std::max<vtkIdType>(1, 262144 / tables.GetNumberOfPixels());

  std::vector<float> previous;
  InitialFaces(medium, cell, previous);
  SweepOutputs outputs;
  outputs.Allocate(medium.GetNumberOfVoxels(), Channels);

  std::vector<RelaxationStep> steps;
  double residual = INFINITY;
  double expectedSweeps = 1.0;
  int sweep = 0;
  bool converged = false;
  while (sweep < settings.MaximumIterations && !converged)
  {
    const Clock::time_point sweepStart = Clock::now();
    SweepFunctor<Channels> functor(medium, tables, cell, walks, previous.data(), outputs);
    double sweepSteps = 0.0;
    double sweepUpdate = 0.0;
    for (vtkIdType begin = 0; begin < voxels; begin += batch)
    {
      const vtkIdType end = std::min(voxels, begin + batch);
      vtkSMPTools::For(begin, end, functor);
      sweepSteps += functor.SweepSteps;
      sweepUpdate = std::max(sweepUpdate, functor.SweepMaxUpdate);
      const double done = (sweep + static_cast<double>(end) / voxels) / expectedSweeps;
      if (progress && !progress(std::min(0.99, done)))
      {
        return false;
      }
    }
    ++sweep;
    previous.swap(outputs.Faces);
    // Relaxation converges geometrically: extrapolate the sweeps left from the last two updates.
    if (std::isfinite(residual) && sweepUpdate > 0.0 && sweepUpdate < residual)
    {
      const double rate = sweepUpdate / residual;
      const double left = std::log(settings.ConvergenceTolerance / sweepUpdate) / std::log(rate);
      expectedSweeps = std::min<double>(settings.MaximumIterations, sweep + std::max(0.0, left));
    }
    else
    {
      expectedSweeps = std::max<double>(expectedSweeps, sweep + 1);
    }
    residual = sweepUpdate;
    converged = residual < settings.ConvergenceTolerance;

    RelaxationStep row;
    row.Level = 0;
    row.Step = sweep;
    row.Elements = static_cast<std::size_t>(voxels);
    row.Rays = static_cast<std::size_t>(voxels) * tables.GetNumberOfPixels();
    row.VoxelSteps = sweepSteps;
    row.Seconds = std::chrono::duration<double>(Clock::now() - sweepStart).count();
    row.MaxUpdate = sweepUpdate;
    steps.push_back(row);
  }

  result.Channels = Channels;
  result.Faces = std::move(previous);
  result.Radiosity = std::move(outputs.Radiosity);
  result.IncidentRadiation = std::move(outputs.IncidentRadiation);
  result.AbsorbedPowerDensity = std::move(outputs.AbsorbedPowerDensity);
  result.Steps = std::move(steps);
  result.Iterations = sweep;
  result.Residual = residual;
  result.Converged = converged;
  result.EmittedPower.assign(Channels, 0.0);
  result.AbsorbedPower.assign(Channels, 0.0);
  result.EscapedPower.assign(Channels, 0.0);
  for (std::size_t n = 0; n < outputs.Emitted.size(); ++n)
  {
    result.EmittedPower[n % Channels] += outputs.Emitted[n];
    result.AbsorbedPower[n % Channels] += outputs.Absorbed[n];
    result.EscapedPower[n % Channels] += outputs.Escaped[n];
  }
  result.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return true;
}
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
  vtkSMPTools::LocalScope(threads, [&]() {
    finished = this->TheMedium.GetNumberOfChannels() == 3
      ? Relax<3>(this->TheMedium, this->Settings, computed, progress)
      : Relax<1>(this->TheMedium, this->Settings, computed, progress);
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
  const std::size_t pixels = 6 * static_cast<std::size_t>(settings.FrameBufferSize) *
    settings.FrameBufferSize;
  const std::array<int, 3>& e = medium.GetExtent();
  const std::size_t templateSteps = pixels * (e[0] + e[1] + e[2]);
  const std::size_t threads = 64; // generous bound on the per-thread gather buffers
  return values * (3 * sizeof(float)            // the medium
           + 2 * FaceCount * sizeof(float)      // previous and new faces
           + 3 * sizeof(float)                  // radiosity, G, absorbed density
           + 3 * sizeof(double))                // per-voxel energy tallies
    + templateSteps * sizeof(TraversalStep) + pixels * (sizeof(CubePixel) + sizeof(PixelWalk)) +
    threads * pixels * medium.GetNumberOfChannels() * 2 * sizeof(float);
}

} // namespace globalcube
