// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Discretisation.h
 * The global cube on one grid at one frame-buffer size: the pixel and traversal tables, the
 * phase tables, the cell model, the transport balance, and the sweep operator over them, and the
 * estimated work of its passes. The flat solver has one, the hierarchical solver one per level.
 */
#ifndef globalcube_Discretisation_h
#define globalcube_Discretisation_h

#include "CellModel.h"
#include "CpuSweep.h"
#include "CubeTables.h"
#include "Effects.h"
#include "Medium.h"
#include "PhaseTables.h"
#include "SweepOperator.h"
#include "TransportBalance.h"

#include <memory>

namespace globalcube
{

struct Discretisation
{
  Discretisation(
    const Medium& medium, int frameBufferSize, const CellModelOptions& options = CellModelOptions())
    : TheMedium(medium)
    , Tables(frameBufferSize, medium.GetSpacing(), medium.GetExtent())
    , Phase(Tables)
    , Cell(Tables, &Phase, options)
  {
    this->Phase.Prepare(medium.Anisotropy);
    for (int k = 0; k < this->Tables.GetNumberOfPixels(); ++k)
    {
      this->StepsPerReceiver += 1.0 + 0.5 * this->Tables.GetTemplateLength(k);
    }
  }
  Discretisation(const Discretisation&) = delete;
  Discretisation& operator=(const Discretisation&) = delete;

  /**
   * Make the sweep operator on @p backend (empty: the CPU) with the transport balance, whose
   * backward pass reports to @p progress; false when that aborted it. A backend that cannot run
   * this grid throws std::runtime_error.
   */
  bool MakeOperator(const SweepOperatorFactory& backend, const BalanceProgress& progress)
  {
    if (!BalanceTransport(this->TheMedium, this->Tables, this->Cell, progress, this->Balance))
    {
      return false;
    }
    const SweepContext context = { this->TheMedium, this->Tables, this->Phase, this->Cell,
      this->Balance };
    this->Operator = backend ? backend(context) : MakeCpuSweep(context);
    return true;
  }

  /// Valid once MakeOperator succeeded.
  SweepOperator& GetOperator() { return *this->Operator; }
  const TransportBalance& GetBalance() const { return this->Balance; }

  /**
   * The work of a sweep of @p receivers, in voxel steps (ProgressPlan.h): their rays, each
   * expected to cross its receiver and half the grid along its direction (its traversal
   * template); every voxel's where the operator gathers every voxel for any receivers.
   */
  double EstimateSweepWork(std::size_t receivers) const
  {
    const bool everyVoxel = receivers > 0 && this->Operator && this->Operator->GathersEveryVoxel();
    return static_cast<double>(everyVoxel ? this->TheMedium.GetNumberOfVoxels() : receivers) *
      this->StepsPerReceiver;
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

  const Medium& TheMedium;
  const CubeTables Tables;
  PhaseTables Phase;
  const CellModel Cell;

private:
  double StepsPerReceiver = 0.0; ///< the voxel steps expected of one receiver's rays
  TransportBalance Balance;
  std::unique_ptr<SweepOperator> Operator;
};

} // namespace globalcube

#endif
