// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGlobalCubeMonteCarlo
 * @brief   Monte Carlo reference solution of the radiative transfer in a voxel volume
 *
 * Solves the same problem as vtkGlobalCubeRadiosity (same input arrays, same model: black cold
 * boundary, constant properties per voxel, isotropic scattering) by analog random walks with a
 * track-length estimator, independently of the global cube. Output: the input with
 * `IncidentRadiation` (G) and `IncidentRadiationError` (one standard error, from the spread of
 * independent batches), and the emitted, absorbed and escaped powers in the field data.
 * Results depend only on Seed, Histories and Batches, not on the number of threads, nor (to
 * round-off) on the number of processes of the Controller the batches are divided among: each
 * process runs every N-th batch and the tallies are summed over all of them, so that every
 * process holds the whole estimate (and the field data's Processes says among how many it was
 * divided).
 */
#ifndef vtkGlobalCubeMonteCarlo_h
#define vtkGlobalCubeMonteCarlo_h

#include "vtkGlobalCubeFiltersModule.h" // For export macro
#include "vtkGlobalCubeVolumeAlgorithm.h"

class VTKGLOBALCUBEFILTERS_EXPORT vtkGlobalCubeMonteCarlo : public vtkGlobalCubeVolumeAlgorithm
{
public:
  static vtkGlobalCubeMonteCarlo* New();
  vtkTypeMacro(vtkGlobalCubeMonteCarlo, vtkGlobalCubeVolumeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Photon bundles per channel (>= 1). Default 1e6.
   */
  vtkSetMacro(Histories, vtkTypeInt64);
  vtkGetMacro(Histories, vtkTypeInt64);
  ///@}

  ///@{
  /**
   * Seed of the random number generator. Default 1.
   */
  vtkSetMacro(Seed, vtkTypeUInt64);
  vtkGetMacro(Seed, vtkTypeUInt64);
  ///@}

  ///@{
  /**
   * Independent batches the histories are split into; their spread gives the standard error.
   * 2 to 100000; default 16.
   */
  vtkSetMacro(Batches, int);
  vtkGetMacro(Batches, int);
  ///@}

protected:
  vtkGlobalCubeMonteCarlo();
  ~vtkGlobalCubeMonteCarlo() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  std::string CheckProperties() const override;

  vtkTypeInt64 Histories = 1000000;
  vtkTypeUInt64 Seed = 1;
  int Batches = 16;

private:
  vtkGlobalCubeMonteCarlo(const vtkGlobalCubeMonteCarlo&) = delete;
  void operator=(const vtkGlobalCubeMonteCarlo&) = delete;
};

#endif
