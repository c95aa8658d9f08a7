// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HierarchicalSolver.h
 * The hierarchical global cube (paper §4, docs/method.md §7c): solve the coarsest level of the
 * Haar hierarchy, then refine level by level where the oracles say, relaxing after each
 * refinement.
 *
 * The elements are the leaves of an octree over the levels of MediumHierarchy (ElementTree.h). A
 * leaf of level m is a receiver on the grid of level m: its global cube (R_m = SolverSettings::
 * GetLevelFrameBufferSize(m)) gathers the scene as level m represents it -- the medium averaged
 * to that level, and the face values of the current leaves, averaged over finer leaves and
 * repeated inside coarser ones. As the thresholds go to 0 every leaf is a voxel and the answer is
 * the flat global cube's; HierarchyLevels = 0 is the flat solve itself.
 *
 * Stages run from level M to 0. Stage l starts by refining every leaf above level l that the
 * static oracle (detail coefficients, MediumHierarchy) or the dynamic oracle (the spread of its
 * face values) selects (RefinementOracles.h), then relaxes (Jacobi: every leaf of every level
 * gathers from the faces of the previous step), applying the oracles again after each
 * relaxation, until the largest relative face update is below the tolerance with nothing left to
 * refine. New children start from their parent by an over operation (paper eq. 33, ChildFaces)
 * that keeps the power leaving the parent.
 */
#ifndef globalcube_HierarchicalSolver_h
#define globalcube_HierarchicalSolver_h

#include "FlatSolver.h"

namespace globalcube
{

class HierarchicalSolver
{
public:
  HierarchicalSolver(const Medium& medium, const SolverSettings& settings);

  /**
   * Run to convergence on @p backend (default: the CPU). Returns false (leaving @p result
   * untouched) when aborted; throws std::invalid_argument for HierarchyLevels out of range and
   * std::runtime_error from a backend that cannot run a level.
   */
  bool Solve(SolverResult& result,
    const FlatSolver::ProgressCallback& progress = FlatSolver::ProgressCallback(),
    const SweepOperatorFactory& backend = SweepOperatorFactory()) const;

  /// Bytes the solver will allocate for this medium and these settings (checked before a run).
  static std::size_t EstimateMemory(const Medium& medium, const SolverSettings& settings);

private:
  const Medium& TheMedium;
  SolverSettings Settings;
};

} // namespace globalcube

#endif
