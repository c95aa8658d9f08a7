// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Discretisation.h
 * The global cube on one grid at one frame-buffer size: the pixel and traversal tables, the
 * phase tables, the cell model, the transport balance, and the sweep operator over them, and the
 * estimated work of its passes. The flat solver has one, the hierarchical solver one per level.
 *
 * With the direct light (DirectLight.h) the operator relaxes the scattered light only: it runs on
 * the medium without its Source (TheMedium), the direct pass on the medium with it (Emitting), and
 * the operator adds the direct light's first-collision source to every sweep.
 *
 * With a schedule of more than one level the gather is multi-level (GatherPyramid.h): the
 * operator, its transport balance and its estimated work use the pyramid's coarse levels.
 */
#ifndef globalcube_Discretisation_h
#define globalcube_Discretisation_h

#include "CellModel.h"
#include "CpuSweep.h"
#include "CubeTables.h"
#include "DirectLight.h"
#include "DirectLightSweep.h"
#include "DistributedSweep.h"
#include "Distribution.h"
#include "Effects.h"
#include "FirstScattering.h"
#include "FlatSolver.h"
#include "GatherPyramid.h"
#include "Medium.h"
#include "PhaseTables.h"
#include "SweepOperator.h"
#include "TransportBalance.h"
#include "VoxelMeans.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace globalcube
{

struct Discretisation
{
  Discretisation(const Medium& medium, int frameBufferSize,
    const CellModelOptions& options = CellModelOptions(), bool directLight = false,
    const GatherSchedule& gather = GatherSchedule())
    : ScatteringMedium(directLight ? std::make_unique<Medium>(WithoutSource(medium)) : nullptr)
    , TheMedium(directLight ? *this->ScatteringMedium : medium)
    , Emitting(medium)
    , Tables(frameBufferSize, medium.GetSpacing(), medium.GetExtent())
    , Phase(Tables)
    , Cell(Tables, &Phase, options)
  {
    this->Phase.Prepare(medium.Anisotropy);
    if (gather.Levels > 1)
    {
      this->Pyramid = std::make_unique<GatherPyramid>(this->TheMedium, frameBufferSize, gather);
    }
    if (this->Pyramid && this->Pyramid->GetNumberOfLevels() > 0)
    {
      this->StepsPerReceiver = this->EstimateMultiLevelSteps();
    }
    else
    {
      for (int k = 0; k < this->Tables.GetNumberOfPixels(); ++k)
      {
        this->StepsPerReceiver += 1.0 + 0.5 * this->Tables.GetTemplateLength(k);
      }
    }
  }
  Discretisation(const Discretisation&) = delete;
  Discretisation& operator=(const Discretisation&) = delete;

  /**
   * Make the sweep operator on @p backend (empty: the CPU) with the transport balance, whose
   * backward pass reports to @p progress; false when that aborted it. A backend that cannot run
   * this grid throws std::runtime_error.
   */
  bool MakeOperator(const SweepOperatorFactory& backend, const BalanceProgress& progress,
    const Distribution* processes = nullptr)
  {
    // Divided, each process takes its share of the receivers of every pass.
    const Distribution* divided =
      processes && processes->GetNumberOfProcesses() > 1 ? processes : nullptr;
    // The backward pass and the direct pass share the progress by their estimated work.
    const double balanceShare =
      this->EstimateBalanceWork() / std::max(1.0, this->EstimateSetupWork());
    const auto part = [&](double from, double share)
    { return [&progress, from, share](double f) { return !progress || progress(from + share * f); }; };
    const Clock::time_point balanceStart = Clock::now();
    if (!BalanceTransport(this->TheMedium, this->Tables, this->Cell, part(0.0, balanceShare),
          this->Balance, divided, this->Pyramid.get()))
    {
      return false;
    }
    this->BalanceSeconds = std::chrono::duration<double>(Clock::now() - balanceStart).count();
    const SweepContext context = { this->TheMedium, this->Tables, this->Phase, this->Cell,
      this->Balance, this->Pyramid.get() };
    this->Operator = MakeAgreed(backend, context, divided);
    if (this->ScatteringMedium)
    {
      this->Direct = std::make_unique<DirectLight>(this->Emitting, this->Tables, this->Cell);
      if (!this->Direct->Compute(part(balanceShare, 1.0 - balanceShare), divided))
      {
        return false;
      }
      this->Operator = MakeDirectLightSweep(std::move(this->Operator), *this->Direct, this->Balance);
    }
    if (divided)
    {
      this->Operator = MakeDistributedSweep(std::move(this->Operator), *divided,
        this->TheMedium.GetNumberOfVoxels(), this->TheMedium.GetNumberOfChannels(),
        this->Balance.GatherWork);
    }
    return true;
  }

  /// The faces of a sweep of zero faces: Q e, or with the direct light its first-collision source.
  void SourceFaces(std::vector<float>& faces) const
  {
    if (this->Direct)
    {
      faces = this->Direct->GetSourceFaces();
      return;
    }
    EmissionFaces(this->TheMedium, this->Cell, faces);
  }
  /// With the direct light, its first-collision source replaced by @p faces
  /// (DirectLight::SetSourceFaces).
  void SetSourceFaces(std::vector<float> faces)
  {
    if (this->Direct)
    {
      this->Direct->SetSourceFaces(std::move(faces));
    }
  }
  /// The faces of the result from the relaxed ones: with the direct light, those the relaxation
  /// does not carry added (the emitters' own, and the lobes' first scattering).
  void AddUnrelaxedFaces(std::vector<float>& faces) const
  {
    if (this->Direct)
    {
      const std::vector<float>& own = this->Direct->GetUnrelaxedFaces();
      for (std::size_t n = 0; n < faces.size(); ++n)
      {
        faces[n] += own[n];
      }
    }
  }
  /// @p incident, the sweeps' G at the voxels' centres, as voxel means (VoxelMeans.h): with the
  /// direct light, the aimed light's part by its exact means (DirectLight::GetAimedMeanShift).
  void ToVoxelMeans(const std::vector<std::uint8_t>& computed, std::vector<float>& incident) const
  {
    if (this->Direct)
    {
      CentresToVoxelMeans(this->Emitting, computed, incident, this->Direct->GetAimedMeanShift(),
        this->Direct->GetAimedSecondDifferences());
      return;
    }
    CentresToVoxelMeans(this->Emitting, computed, incident);
  }
  /**
   * Append to @p rows the convergence table's rows of MakeOperator for level @p level: the
   * transport balance's backward pass and, where there is one, the direct pass.
   */
  void AppendSetupRows(int level, std::vector<RelaxationStep>& rows) const
  {
    const EffectsAnalysis effects = AnalyseEffects(this->TheMedium);
    RelaxationStep balance = SetupRow(RelaxationStep::Kind::Balance, level);
    balance.Elements = effects.Voxels - effects.Empty;
    balance.Rays = balance.Elements * static_cast<std::size_t>(this->Tables.GetNumberOfPixels());
    balance.Seconds = this->BalanceSeconds;
    rows.push_back(balance);
    if (this->Direct)
    {
      RelaxationStep direct = SetupRow(RelaxationStep::Kind::DirectLight, level);
      direct.Elements = this->TheMedium.GetNumberOfVoxels();
      direct.Rays = static_cast<std::size_t>(
        std::llround(this->Direct->GetRaysPerReceiver() * static_cast<double>(direct.Elements)));
      direct.Seconds = this->Direct->GetSeconds();
      rows.push_back(direct);
    }
  }
  /// A row of the setup (RelaxationStep::Kind) at level @p level: no update, change or estimate.
  static RelaxationStep SetupRow(RelaxationStep::Kind kind, int level)
  {
    RelaxationStep row;
    row.Type = kind;
    row.Level = level;
    row.Step = 0;
    row.MaxUpdate = NAN;
    row.Change = NAN;
    row.ErrorEstimate = NAN;
    return row;
  }

  /// The direct light, once MakeOperator made it (null without).
  const DirectLight* GetDirectLight() const { return this->Direct.get(); }

  /// Valid once MakeOperator succeeded.
  SweepOperator& GetOperator() { return *this->Operator; }
  const TransportBalance& GetBalance() const { return this->Balance; }

  /**
   * The work of a sweep of @p receivers, in voxel steps (ProgressPlan.h): their rays, each
   * expected to cross its receiver and half the grid along its direction (its traversal
   * template).
   */
  double EstimateSweepWork(std::size_t receivers) const
  {
    return static_cast<double>(receivers) * this->StepsPerReceiver;
  }
  /**
   * The work of the transport balance's backward pass: the rays of every voxel that is not
   * empty, each of whose steps adds to the accumulators of the faces it passes where a sweep's
   * step only reads them (BackwardStepCost sweep steps).
   */
  double EstimateBalanceWork() const
  {
    constexpr double BackwardStepCost = 2.0;
    const EffectsAnalysis effects = AnalyseEffects(this->TheMedium);
    return BackwardStepCost * this->EstimateSweepWork(effects.Voxels - effects.Empty);
  }
  /**
   * The work of making the operator: the backward pass, and the direct pass where there is one
   * (two passes over every receiver, each aiming some tens of rays across half the grid, and
   * where the first scattering leaves as lobes two passes over a sweep's rays).
   */
  double EstimateSetupWork() const
  {
    constexpr double RaysPerReceiver = 32.0;
    const std::array<int, 3>& e = this->TheMedium.GetExtent();
    double direct = 0.0;
    if (this->ScatteringMedium)
    {
      const std::size_t voxels = this->TheMedium.GetNumberOfVoxels();
      direct = 2.0 * RaysPerReceiver * 0.5 * (e[0] + e[1] + e[2]) * voxels;
      if (FirstScattering::AnyLobe(this->Emitting))
      {
        direct += 2.0 * this->EstimateSweepWork(voxels);
      }
    }
    return this->EstimateBalanceWork() + direct;
  }

private:
  /// The medium the operator relaxes where the direct light carries the Source.
  std::unique_ptr<const Medium> ScatteringMedium;

public:
  const Medium& TheMedium;
  /// The medium with its Source (the same as TheMedium without the direct light).
  const Medium& Emitting;
  const CubeTables Tables;
  PhaseTables Phase;
  const CellModel Cell;

private:
  using Clock = std::chrono::steady_clock;
  double StepsPerReceiver = 0.0; ///< the voxel steps expected of one receiver's rays
  double BalanceSeconds = 0.0;   ///< MakeOperator's backward pass
  std::unique_ptr<GatherPyramid> Pyramid; ///< null: the gather is single-level
  TransportBalance Balance;
  std::unique_ptr<DirectLight> Direct;
  std::unique_ptr<SweepOperator> Operator;

  /**
   * The operator on @p backend; divided, a backend that fails on any process throws on all, so
   * that all of them run the CPU backend instead or stop together.
   */
  static std::unique_ptr<SweepOperator> MakeAgreed(
    const SweepOperatorFactory& backend, const SweepContext& context, const Distribution* divided)
  {
    if (!backend)
    {
      return MakeCpuSweep(context);
    }
    std::unique_ptr<SweepOperator> made;
    std::string failure;
    try
    {
      made = backend(context);
    }
    catch (const std::runtime_error& error)
    {
      failure = error.what();
    }
    if (divided)
    {
      std::vector<double> failed = { failure.empty() ? 0.0 : 1.0 };
      divided->AllReduceMaximum(failed);
      if (failed[0] > 0.0 && failure.empty())
      {
        failure = "the accelerated backend failed on another process";
      }
    }
    if (!failure.empty())
    {
      throw std::runtime_error(failure);
    }
    return made;
  }

  /**
   * The steps of one receiver's multi-level rays: each pixel's template to the near field (at
   * most), then, per coarse level, the cells of its distances along half the grid's diagonal.
   */
  double EstimateMultiLevelSteps() const
  {
    const std::array<int, 3>& e = this->TheMedium.GetExtent();
    const std::array<double, 3>& h = this->TheMedium.GetSpacing();
    const double reach = 0.5 *
      std::sqrt(std::pow(e[0] * h[0], 2) + std::pow(e[1] * h[1], 2) + std::pow(e[2] * h[2], 2));
    const double edge = std::max(h[0], std::max(h[1], h[2]));
    const double nearField = this->Pyramid->GetLevel(1).Start;
    double cells = 0.0;
    for (int m = 1; m <= this->Pyramid->GetNumberOfLevels(); ++m)
    {
      const GatherPyramid::Level& level = this->Pyramid->GetLevel(m);
      const double end =
        m < this->Pyramid->GetNumberOfLevels() ? this->Pyramid->GetLevel(m + 1).Start : reach;
      const double length = std::max(0.0, std::min(end, reach) - level.Start);
      cells += length / (level.Scale * edge);
    }
    double steps = 0.0;
    for (int k = 0; k < this->Tables.GetNumberOfPixels(); ++k)
    {
      const double fine = 0.5 * this->Tables.GetTemplateLength(k);
      steps += 1.0 + std::min(fine, nearField / edge) + cells;
    }
    return steps;
  }

  static Medium WithoutSource(const Medium& medium)
  {
    Medium scattering = medium;
    std::fill(scattering.Emission.begin(), scattering.Emission.end(), 0.0f);
    return scattering;
  }
};

} // namespace globalcube

#endif
