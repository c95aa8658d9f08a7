// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Discretisation.h
 * The global cube on one grid at one frame-buffer size: the pixel and traversal tables, the
 * phase tables, the cell model, the transport balance, and the sweep operator over them. The flat
 * solver has one, the hierarchical solver one per level.
 */
#ifndef globalcube_Discretisation_h
#define globalcube_Discretisation_h

#include "CellModel.h"
#include "CpuSweep.h"
#include "CubeTables.h"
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
  }
  Discretisation(const Discretisation&) = delete;
  Discretisation& operator=(const Discretisation&) = delete;

  /// The sweep operator on @p backend (empty: the CPU), made with the transport balance on the
  /// first call; a backend that cannot run this grid throws std::runtime_error.
  SweepOperator& GetOperator(const SweepOperatorFactory& backend)
  {
    if (!this->Operator)
    {
      this->Balance = BalanceTransport(this->TheMedium, this->Tables, this->Cell);
      const SweepContext context = { this->TheMedium, this->Tables, this->Phase, this->Cell,
        this->Balance };
      this->Operator = backend ? backend(context) : MakeCpuSweep(context);
    }
    return *this->Operator;
  }

  /// Valid once GetOperator was called.
  const TransportBalance& GetBalance() const { return this->Balance; }

  const Medium& TheMedium;
  const CubeTables Tables;
  PhaseTables Phase;
  const CellModel Cell;

private:
  TransportBalance Balance;
  std::unique_ptr<SweepOperator> Operator;
};

} // namespace globalcube

#endif
