// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkGlobalCubeSummary.h
 * The run summary every solve leaves in its output's field data (and the CLI writes as JSON), and
 * the convergence table of output port 2.
 */
#ifndef vtkGlobalCubeSummary_h
#define vtkGlobalCubeSummary_h

#include "FlatSolver.h"
#include "Medium.h"

#include <string>
#include <vector>

class vtkFieldData;
class vtkTable;

struct vtkGlobalCubeSummary
{
  std::string Backend;       ///< "CPU" or "OpenGL": where the sweeps ran
  std::string BackendChoice; ///< why (Backend Auto), empty when the backend was asked for
  std::string Device;
  std::string Effects;
  std::string Accuracy; ///< the preset's name ("custom": the properties as set)
  int FrameBufferSize = 0;
  /// The multi-level gather's settings (GatherPyramid.h; the footprint recorded where
  /// GatherLevels > 1).
  int GatherLevels = 1;
  double GatherFootprint = 0.0;
  /// The processes the sweeps were divided among (DistributedSweep.h).
  int Processes = 1;
  double ConvergenceTolerance = 0.0;
  int Iterations = 0;
  bool Converged = false;
  double Residual = 0.0;
  /// The relative error of G the relaxation leaves (RelaxationStep::ErrorEstimate, the last step's).
  double ErrorEstimate = 1.0;
  /// The relative change of G made by the gathers of every voxel that end a run
  /// (SolverResult::GatherChange).
  double GatherChange = 0.0;
  double Seconds = 0.0;
  std::vector<double> EmittedPower;
  std::vector<double> AbsorbedPower;
  std::vector<double> EscapedPower;
  /// Smallest and largest correction of the conservative gather (TransportBalance.h).
  std::vector<double> TransportCorrection;
  /// The direct pass (DirectLight.h), where it ran.
  globalcube::SolverResult::DirectPass DirectLight;
  /// Elements at each level of the hierarchy (one level: the flat solve).
  std::vector<double> LeavesPerLevel;

  void SetFromResult(const globalcube::SolverResult& result);
  /// |emitted - absorbed - escaped| / emitted, the largest over the channels (0 if nothing emits).
  double EnergyBalanceError() const;
  void AddToFieldData(vtkFieldData* fieldData) const;

  /// "CPU, N threads (STDThread)"
  static std::string DescribeCPU(int requestedThreads);
  /// The convergence table of @p result: its setup's rows, then its sweeps (RelaxationStep).
  static void FillConvergenceTable(vtkTable* table, const globalcube::SolverResult& result);
};

#endif
