// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SweepOperator.h
 * One relaxation sweep of the global cube, S' = Q e + K S: every receiver gathers the current face
 * values into its six R x R frusta and its cell model updates its faces. The relaxation (Jacobi
 * or GMRES, Relaxation.h) drives an operator through this interface; the CPU backend
 * (CpuSweep.h) and the OpenGL backend (vtkGlobalCubeOpenGLSweepBackend) implement it with the same
 * discretisation. An operator keeps its faces where it computes them: the Jacobi relaxation
 * loads them once and reads the outputs once.
 */
#ifndef globalcube_SweepOperator_h
#define globalcube_SweepOperator_h

#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace globalcube
{
class CellModel;
class CubeTables;
class GatherPyramid;
class Medium;
class PhaseTables;
struct TransportBalance;

/// Per voxel and channel results of one sweep (index voxel * channels + channel; faces
/// (voxel * 6 + face) * channels + channel).
struct SweepOutputs
{
  std::vector<float> Faces;
  std::vector<float> Radiosity;
  std::vector<float> IncidentRadiation;
  std::vector<float> AbsorbedPowerDensity;
  std::vector<double> Emitted;
  std::vector<double> Absorbed;
  std::vector<double> Escaped; ///< with the new faces

  void Allocate(std::size_t voxels, int channels)
  {
    const std::size_t values = voxels * channels;
    this->Faces.assign(values * 6, 0.0f);
    this->Radiosity.assign(values, 0.0f);
    this->IncidentRadiation.assign(values, 0.0f);
    this->AbsorbedPowerDensity.assign(values, 0.0f);
    this->Emitted.assign(values, 0.0);
    this->Absorbed.assign(values, 0.0);
    this->Escaped.assign(values, 0.0);
  }
};

/// Optical thickness (sigma_t times the smallest voxel edge) from which a voxel's faces are shaded
/// separately (1 - P_u is then above 2%); the same for both backends.
constexpr float ThickOpticalSize = 0.05f;

/// What a sweep measured.
struct SweepTally
{
  double MaxUpdate = 0.0;  ///< largest relative change of a face value
  double VoxelSteps = 0.0; ///< voxels composited along all rays
  /// Over the receivers and channels, the voxel volume times |G - G of the operator's sweep
  /// before| (IncidentChange) and times G (Incident): their ratio is the relative change of G the
  /// sweep made, which reads as light, where MaxUpdate is dominated by the darkest faces.
  double IncidentChange = 0.0;
  double Incident = 0.0;
  /// Divided among processes (DistributedSweep.h): the seconds this process spent exchanging the
  /// receivers' new faces after all had gathered, the bytes it received, and the slowest and the
  /// mean of the processes' seconds gathering their shares (their ratio is the load imbalance).
  double ExchangeSeconds = 0.0;
  double ExchangedBytes = 0.0;
  double SlowestGatherSeconds = 0.0;
  double MeanGatherSeconds = 0.0;

  /// Adds the work of @p other, a sweep of another level in the same step.
  void AddWork(const SweepTally& other)
  {
    this->VoxelSteps += other.VoxelSteps;
    this->ExchangeSeconds += other.ExchangeSeconds;
    this->ExchangedBytes += other.ExchangedBytes;
    this->SlowestGatherSeconds += other.SlowestGatherSeconds;
    this->MeanGatherSeconds += other.MeanGatherSeconds;
  }

  /// Adds a receiver's @p count values of G, @p after this sweep and @p before it.
  void AddIncident(const float* before, const float* after, std::size_t count, double volume)
  {
    for (std::size_t n = 0; n < count; ++n)
    {
      this->IncidentChange += volume * std::fabs(static_cast<double>(after[n]) - before[n]);
      this->Incident += volume * after[n];
    }
  }
  /// IncidentChange over Incident (0 where there is no light).
  double GetRelativeIncidentChange() const
  {
    return this->Incident > 0.0 ? this->IncidentChange / this->Incident : 0.0;
  }
};

/// The relative change of G (SweepTally) from @p before to @p after, per value of one grid.
inline double RelativeIncidentChange(const std::vector<float>& before, const std::vector<float>& after)
{
  SweepTally tally;
  tally.AddIncident(before.data(), after.data(), after.size(), 1.0);
  return tally.GetRelativeIncidentChange();
}

/// What every operator is built from: the medium and the tables of the discretisation, the
/// correction that makes its gather conservative (the gathers see the faces times
/// Balance.Correction; the escaped power is Balance.EscapedPower of the new faces), and the
/// coarse levels of a multi-level gather (null: single-level; the balance is then that of the
/// multi-level gather).
struct SweepContext
{
  const Medium& TheMedium;
  const CubeTables& Tables;
  const PhaseTables& Phase;
  const CellModel& Cell;
  const TransportBalance& Balance;
  const GatherPyramid* Pyramid = nullptr;
};

class SweepOperator
{
public:
  virtual ~SweepOperator() = default;

  /// The faces the next sweep gathers from.
  virtual void LoadFaces(const std::vector<float>& faces) = 0;
  /**
   * Gather only @p receivers (voxel indices, ascending) in the following sweeps; empty: every
   * voxel (the default). The hierarchy gathers its leaf elements this way. The outputs of other
   * voxels are then unspecified, so the faces must be loaded before each sweep (ChainFaces does
   * not apply). An operator may gather more voxels than asked for.
   */
  virtual void SetReceivers(const std::vector<std::size_t>& receivers) = 0;
  /**
   * Gather every receiver from the loaded faces. @p progress is called between batches with the
   * fraction of this sweep done; when it returns false the sweep stops and returns false.
   */
  virtual bool Sweep(const std::function<bool(double)>& progress, SweepTally& tally) = 0;
  /// The faces of the last sweep become the faces the next sweep gathers from.
  virtual void ChainFaces() = 0;
  /// The faces the last sweep computed.
  virtual void StoreFaces(std::vector<float>& faces) = 0;
  /// Everything the last sweep computed.
  virtual void StoreOutputs(SweepOutputs& outputs) = 0;
  /// The device the sweeps run on, for the run summary.
  virtual std::string GetDeviceDescription() const = 0;
};

/// Builds the operator of a run; throws std::runtime_error with a user-facing message when the
/// backend cannot run this medium.
using SweepOperatorFactory = std::function<std::unique_ptr<SweepOperator>(const SweepContext&)>;

} // namespace globalcube

#endif
