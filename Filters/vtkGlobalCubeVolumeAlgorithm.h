// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGlobalCubeVolumeAlgorithm
 * @brief   superclass of the filters that solve radiative transfer in a voxel volume
 *
 * Reads the participating medium from a vtkImageData: the input arrays to process are 0 Source,
 * 1 Opacity, 2 Albedo (optional) and 3 Anisotropy (optional), by default the point (else cell)
 * arrays of those names. Holds the properties every solver of the medium shares, always requests
 * the whole input extent (every voxel sees all others), and writes result arrays back with the
 * association of the input.
 */
#ifndef vtkGlobalCubeVolumeAlgorithm_h
#define vtkGlobalCubeVolumeAlgorithm_h

#include "vtkGlobalCubeFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string>

namespace globalcube
{
class Medium;
}
class vtkGlobalCubeControllerDistribution;
class vtkImageData;
class vtkMultiProcessController;
struct vtkGlobalCubeInputLayout;

class VTKGLOBALCUBEFILTERS_EXPORT vtkGlobalCubeVolumeAlgorithm : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkGlobalCubeVolumeAlgorithm, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The distance over which Opacity is the fraction of light removed: extinction
   * sigma_t = -ln(1 - alpha) / OpacityUnitDistance (VTK's ScalarOpacityUnitDistance convention).
   * 0 (the default) means the mean voxel spacing, i.e. opacity per voxel.
   */
  vtkSetMacro(OpacityUnitDistance, double);
  vtkGetMacro(OpacityUnitDistance, double);
  ///@}

  ///@{
  /**
   * Single-scattering albedo used where the input has no Albedo array. Default 0.5.
   */
  vtkSetMacro(Albedo, double);
  vtkGetMacro(Albedo, double);
  ///@}

  ///@{
  /**
   * Threads of the CPU computation; 0 (the default) uses every core.
   */
  vtkSetMacro(NumberOfThreads, int);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * The processes the work is divided among (the radiosity's receivers, the Monte Carlo's
   * batches), each of which holds the whole answer and outputs its own piece of it. Default: the
   * global controller (MPI ranks under pvbatch and pvserver; none, or one process, elsewhere: the
   * work runs here alone).
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkGlobalCubeVolumeAlgorithm();
  ~vtkGlobalCubeVolumeAlgorithm() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * The first property outside its range, as one sentence naming it, its value and the range;
   * empty when all are valid. (Properties are not clamped when set: a value out of range is the
   * caller's mistake, reported when the filter runs.) Subclasses add theirs.
   */
  virtual std::string CheckProperties() const;
  /// "@p name @p value must be @p requirement" unless @p valid; else empty.
  static std::string RangeProblem(
    const char* name, double value, bool valid, const std::string& requirement);

  /**
   * Input array @p idx (SetInputArrayToProcess) and its association. A selection by name finds
   * the array among the point data, else the cell data, whatever association it asks for: a
   * voxel array is either (ParaView's panel names the association before it knows the input).
   */
  vtkDataArray* GetVoxelArray(int idx, vtkInformationVector** inputVector, int& association);

  /**
   * Check the properties, read and check the medium; on bad input report the error and return
   * false. Divided among processes (Controller), every process must call it: a problem on any of
   * them is reported on all (with the process it was found on), and so are inputs that differ
   * between them, so that none goes on alone into the divided work.
   */
  bool ReadMedium(vtkInformationVector** inputVector, globalcube::Medium& medium,
    vtkGlobalCubeInputLayout& layout);

  /**
   * Crops @p output, computed for the whole volume, to the extent asked of port 0 (in a parallel
   * pipeline, this process's piece), so that the pieces of several processes do not overlap.
   */
  static void KeepRequestedPiece(vtkImageData* output, vtkInformationVector* outputVector);

  /// @p problem, or the first process's where the work is divided and another has one, or the
  /// processes' inputs differing; empty where all is well. Collective.
  std::string AgreeOnInput(const std::string& problem, const globalcube::Medium& medium) const;
  /// @p problem, or the first process's where the work is divided and another has one ("process
  /// N of M: ..."); empty where none has one. Collective.
  std::string AgreeOnProblem(const std::string& problem) const;
  /// How many of the Controller's processes run on this host (this one included): they share its
  /// memory. Collective.
  int CountProcessesOnThisHost() const;
  /// The processes of the Controller as the core's Distribution; null where there is one.
  std::unique_ptr<vtkGlobalCubeControllerDistribution> MakeDistribution() const;

  double OpacityUnitDistance = 0.0;
  double Albedo = 0.5;
  int NumberOfThreads = 0;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkGlobalCubeVolumeAlgorithm(const vtkGlobalCubeVolumeAlgorithm&) = delete;
  void operator=(const vtkGlobalCubeVolumeAlgorithm&) = delete;
};

#endif
