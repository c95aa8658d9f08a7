// SPDX-License-Identifier: BSD-3-Clause
#include "FlatSolver.h"

#include "DiffusionPreconditioner.h"
#include "Discretisation.h"
#include "Relaxation.h"
#include "VoxelTraversal.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace globalcube
{
namespace
{
using Clock = std::chrono::steady_clock;

/// The flat solve of one medium: the voxels are the receivers.
class FlatRun
{
public:
  FlatRun(const Medium& medium, const SolverSettings& settings,
    const FlatSolver::ProgressCallback& progress, const SweepOperatorFactory& factory)
    : Settings(settings)
    , Progress(progress)
    , Grid(medium, settings.FrameBufferSize)
    , Operator(Grid.GetOperator(factory))
  {
  }

  /// Run to convergence; false when aborted.
  bool Run(SolverResult& result)
  {
    const Clock::time_point start = Clock::now();
    const Medium& medium = this->Grid.TheMedium;
    std::vector<float> faces;
    EmissionFaces(medium, this->Grid.Cell, faces);
    const std::size_t voxels = medium.GetNumberOfVoxels();
    RelaxationStep row;
    row.Elements = voxels;
    row.Rays = voxels * this->Grid.Tables.GetNumberOfPixels();
    Relaxation relaxation(this->Operator, faces, this->Settings, this->Progress, row);
    const Relaxation::Method method = Relaxation::Choose(this->Settings);
    std::unique_ptr<DiffusionPreconditioner> diffusion;
    if (method != Relaxation::Method::Jacobi && Relaxation::UsesDiffusion(this->Settings))
    {
      diffusion = std::make_unique<DiffusionPreconditioner>(medium, this->Grid.Cell);
      relaxation.SetPreconditioner(diffusion.get());
    }
    if (!relaxation.Run(std::move(faces), method))
    {
      return false;
    }
    SweepOutputs outputs;
    this->Operator.StoreOutputs(outputs);
    result.TakeOutputs(std::move(outputs), medium.GetNumberOfChannels());
    result.Device = this->Operator.GetDeviceDescription();
    result.Steps = std::move(relaxation.GetSteps());
    result.Iterations = static_cast<int>(result.Steps.size());
    result.Residual = relaxation.GetResidual();
    result.Converged = result.Residual < this->Settings.ConvergenceTolerance;
    result.Accelerated = relaxation.UsedGmres();
    result.Preconditioned = result.Accelerated && diffusion;
    HierarchyLevel cells;
    cells.Extent = medium.GetExtent();
    cells.Spacing = medium.GetSpacing();
    cells.IsLeaf.assign(voxels, 1);
    cells.RefinedBy.assign(voxels, 0);
    cells.Radiosity = result.Radiosity;
    result.Hierarchy.assign(1, std::move(cells));
    result.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return true;
  }

private:
  const SolverSettings& Settings;
  const FlatSolver::ProgressCallback& Progress;
  Discretisation Grid;
  SweepOperator& Operator;
};
} // namespace

void SolverResult::TakeOutputs(SweepOutputs&& outputs, int channels)
{
  this->Channels = channels;
  this->Faces = std::move(outputs.Faces);
  this->Radiosity = std::move(outputs.Radiosity);
  this->IncidentRadiation = std::move(outputs.IncidentRadiation);
  this->AbsorbedPowerDensity = std::move(outputs.AbsorbedPowerDensity);
  this->EmittedPower.assign(channels, 0.0);
  this->AbsorbedPower.assign(channels, 0.0);
  this->EscapedPower.assign(channels, 0.0);
  for (std::size_t n = 0; n < outputs.Emitted.size(); ++n)
  {
    this->EmittedPower[n % channels] += outputs.Emitted[n];
    this->AbsorbedPower[n % channels] += outputs.Absorbed[n];
    this->EscapedPower[n % channels] += outputs.Escaped[n];
  }
}

FlatSolver::FlatSolver(const Medium& medium, const SolverSettings& settings)
  : TheMedium(medium)
  , Settings(settings)
{
}

bool FlatSolver::Solve(
  SolverResult& result, const ProgressCallback& progress, const SweepOperatorFactory& backend) const
{
  bool finished = false;
  SolverResult computed;
  // ParaView's VTK defaults to the Sequential SMP backend; the relaxation needs every core.
  const vtkSMPTools::Config threads(this->Settings.NumberOfThreads, "STDThread", false);
  vtkSMPTools::LocalScope(threads,
    [&]()
    { finished = FlatRun(this->TheMedium, this->Settings, progress, backend).Run(computed); });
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
