// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGlobalCubeRadiosity
 * @brief   volume radiosity of a scattering, absorbing, emitting volume by the global cube
 *
 * vtkGlobalCubeRadiosity computes the equilibrium of light in a volume given per voxel (point or
 * cell data of a vtkImageData) by its emitted radiance (Source, input array 0), its opacity per
 * OpacityUnitDistance (Opacity, array 1) and optionally its single-scattering albedo (Albedo,
 * array 2; otherwise the Albedo property) and Henyey-Greenstein anisotropy (Anisotropy, array 3).
 * Each array has 1 (gray) or 3 (RGB) components. The boundary of the image is black and cold.
 *
 * Around every voxel the filter projects the whole volume onto the six faces of a cube of
 * FrameBufferSize x FrameBufferSize pixels (the global cube), applies the precomputed correction
 * tables and relaxes (Jacobi) the six per-face radiances of every voxel until the largest relative
 * update is below ConvergenceTolerance. With HierarchyLevels M > 0 it first solves the Haar
 * lowpass of level M and refines where the static and dynamic oracles say (the hierarchical
 * global cube). See docs/method.md for the model and its derivation.
 *
 * Output port 0 is the input with the arrays `Radiosity` (mean outgoing radiance S),
 * `RadiosityFaces` (S per face -X, +X, -Y, +Y, -Z, +Z), `IncidentRadiation` (G averaged over
 * the voxel, the active scalars) and `AbsorbedPower` (per unit volume), and the run's summary in
 * its field data. Output port 1 is the
 * element hierarchy (a vtkMultiBlockDataSet, one image block "Level m" per level with cell arrays
 * `IsLeaf`, `RefinedBy` (0 none, 1 static, 2 dynamic, 3 both oracles) and `Radiosity`), port 2 the
 * convergence log (a vtkTable, one row per relaxation step: its kind, level, elements, rays,
 * seconds, largest face update, the share of the light it moved and the error of G it leaves;
 * divided among processes, also the seconds and bytes of the exchange and the load imbalance;
 * before them the rows of the setup, Kind Setup, Balance and DirectLight, Step 0, whose seconds
 * with the steps' make up the summary's Seconds).
 *
 * Each run simulates only what its data call for (docs/method.md, "Effects"): three identical
 * channels are solved as one, only scattering voxels gather while the light is relaxed, a volume
 * that does not scatter takes one transport pass. The field data's `Effects` says what was
 * simulated and what skipped.
 *
 * Bad input (missing arrays, values out of range, a run that does not fit in MemoryLimit) is
 * reported with vtkErrorMacro and produces empty outputs. An aborted run keeps the previous output.
 */
#ifndef vtkGlobalCubeRadiosity_h
#define vtkGlobalCubeRadiosity_h

#include "vtkGlobalCubeFiltersModule.h" // For export macro
#include "vtkGlobalCubeVolumeAlgorithm.h"

#include "Settings.h"        // For the choices, limits and defaults
#include "vtkSmartPointer.h" // For the accelerated backend
#include <memory>            // For std::unique_ptr
#include <vector>            // For the per-level frame-buffer sizes

class vtkMultiBlockDataSet;
class vtkTable;
class vtkGlobalCubeSweepBackend;
struct vtkGlobalCubeSummary;
namespace globalcube
{
class Medium;
struct SolverResult;
struct SolverSettings;
}

class VTKGLOBALCUBEFILTERS_EXPORT vtkGlobalCubeRadiosity : public vtkGlobalCubeVolumeAlgorithm
{
public:
  static vtkGlobalCubeRadiosity* New();
  vtkTypeMacro(vtkGlobalCubeRadiosity, vtkGlobalCubeVolumeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Where the global cube runs (globalcube::Backend).
  enum BackendType
  {
    AUTO = 0,   ///< OpenGL on a GPU, else the CPU
    OPENGL = 1, ///< VTK's OpenGL 3D-texture path
    CPU = 2     ///< exact voxel traversal, threaded
  };

  ///@{
  /**
   * Pixels along each edge of a global cube face, R (the paper's frame-buffer size).
   * Every receiver gathers 6 R^2 rays. 1 to 1024; default 16.
   */
  vtkSetMacro(FrameBufferSize, int);
  vtkGetMacro(FrameBufferSize, int);
  ///@}

  ///@{
  /**
   * Relaxation stops when the largest relative change of a face radiance in one step is below this
   * value. In (0, 1); default 1e-4.
   */
  vtkSetMacro(ConvergenceTolerance, double);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  ///@{
  /**
   * Relaxation steps at most (>= 1). A run that stops here reports Converged = 0. Default 1000.
   */
  vtkSetMacro(MaximumIterations, int);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * The backend (AUTO, OPENGL or CPU). Default AUTO. Both backends compute the same discretisation
   * and agree to float round-off. AUTO runs OpenGL when the headless context is a GPU that offers
   * what the shaders need; on Mesa's software renderer, which runs on the same cores as the CPU
   * backend and is slower there (docs/benchmarks.md, bench backends), or without a usable
   * context, it runs the CPU backend, saying why in the run summary's BackendChoice (a warning
   * only when the OpenGL path failed during the run). OPENGL runs on the context of Device whatever it is, and fails with an
   * error when it cannot.
   */
  vtkSetMacro(Backend, int);
  vtkGetMacro(Backend, int);
  void SetBackendToAuto() { this->SetBackend(AUTO); }
  void SetBackendToOpenGL() { this->SetBackend(OPENGL); }
  void SetBackendToCPU() { this->SetBackend(CPU); }
  ///@}

  /// The OpenGL device (globalcube::Device).
  enum DeviceType
  {
    /// a GPU through EGL's device platform where there is one, else software
    AUTO_DEVICE = 0,
    /// Mesa's llvmpipe through EGL's surfaceless platform
    SOFTWARE = 1,
    /// a GPU through EGL's device platform (an error where there is none)
    GPU = 2
  };

  ///@{
  /**
   * Where the OpenGL backend's headless context comes from (AUTO_DEVICE, SOFTWARE, GPU).
   * Default AUTO_DEVICE. No X server or DISPLAY is needed for any of them.
   */
  vtkSetMacro(Device, int);
  vtkGetMacro(Device, int);
  void SetDeviceToAuto() { this->SetDevice(AUTO_DEVICE); }
  void SetDeviceToSoftware() { this->SetDevice(SOFTWARE); }
  void SetDeviceToGPU() { this->SetDevice(GPU); }
  ///@}

  /// How the relaxation converges (globalcube::Acceleration).
  enum AccelerationType
  {
    /// JACOBI while it converges fast, then DIFFUSION
    AUTO_ACCELERATION = 0,
    /// plain Jacobi sweeps (paper eq. 21)
    JACOBI = 1,
    /// GMRES with the sweep as its operator
    KRYLOV = 2,
    /// GMRES preconditioned by diffusion synthetic acceleration
    DIFFUSION = 3
  };

  ///@{
  /**
   * Acceleration of the relaxation (AUTO_ACCELERATION, JACOBI, KRYLOV or DIFFUSION). Jacobi's
   * error shrinks by about the albedo per sweep, which stalls in thick media at albedo near 1;
   * GMRES reaches the same answer in far fewer sweeps there, and GMRES preconditioned by a
   * diffusion solve of the slow, smooth error modes (DIFFUSION) in fewer still (docs/benchmarks.md,
   * bench albedo). Default AUTO_ACCELERATION.
   */
  vtkSetMacro(Acceleration, int);
  vtkGetMacro(Acceleration, int);
  ///@}

  /// Whether the light straight from the emitters is computed by rays aimed at them
  /// (globalcube::DirectLighting).
  enum DirectLightType
  {
    /// where the emission is compact: a small share of the voxels emits most of the light
    AUTO_DIRECT_LIGHT = 0,
    DIRECT_LIGHT_ON = 1,
    /// the global cube gathers the emitters with the rest of the light
    DIRECT_LIGHT_OFF = 2
  };

  ///@{
  /**
   * The direct light (AUTO_DIRECT_LIGHT, DIRECT_LIGHT_ON or DIRECT_LIGHT_OFF): the light that
   * reaches each voxel straight from the emitters, by rays aimed at clusters of them with exact
   * transmittance, before the global cube relaxes the scattered light. It removes the ray effects
   * of small bright sources (voxels left dark between the cube's fixed directions). Auto runs it
   * where a small share of the voxels emits most of the light (docs/method.md §4c); the run summary
   * says which and why. Default AUTO_DIRECT_LIGHT.
   */
  vtkSetMacro(DirectLight, int);
  vtkGetMacro(DirectLight, int);
  ///@}

  ///@{
  /**
   * Levels M of the hierarchy above the voxels (paper §4): the run solves the Haar lowpass of
   * level M (cells of 2^M voxels per edge) first and refines where the oracles say, level by
   * level, down to the voxels. 0 (the default) is the flat global cube. At most
   * ceil(log2(largest extent)).
   */
  vtkSetMacro(HierarchyLevels, int);
  vtkGetMacro(HierarchyLevels, int);
  ///@}

  ///@{
  /**
   * The static oracle: a cluster is refined where a Haar detail coefficient inside it exceeds
   * EmissionThreshold times the largest Source (emission) or OpacityThreshold (opacity, which is
   * in [0, 1]). Lower values refine more and approach the flat solve. Finite and >= 0; default
   * 0.05 each.
   */
  vtkSetMacro(EmissionThreshold, double);
  vtkGetMacro(EmissionThreshold, double);
  vtkSetMacro(OpacityThreshold, double);
  vtkGetMacro(OpacityThreshold, double);
  ///@}

  ///@{
  /**
   * The dynamic oracle: a cluster is refined when its face values differ by more than this
   * fraction of the scene's radiosity range (largest minus smallest face value of the current
   * elements, per channel), checked after every relaxation step. Finite and >= 0; default 0.05.
   */
  vtkSetMacro(RadiosityThreshold, double);
  vtkGetMacro(RadiosityThreshold, double);
  ///@}

  ///@{
  /**
   * Sweeps of every voxel at FrameBufferSize from the hierarchy's converged light, at the end of a
   * hierarchical run (the final gather): voxels inside coarse elements then see the scene at full
   * resolution, and each sweep brings the answer closer to the flat solve's (docs/benchmarks.md).
   * 1 to 100; default 2.
   */
  vtkSetMacro(FinalGathers, int);
  vtkGetMacro(FinalGathers, int);
  ///@}

  ///@{
  /**
   * The multi-level gather (both backends; docs/method.md §3b): beyond a near field a pixel's ray
   * samples cells of 2^m voxels, coarser with distance, whose transmittance and radiance are
   * pre-integrated along the six directions of the cube's faces, so that its steps grow with the
   * logarithm of the grid's size. GatherLevels counts the levels of cells a ray samples, the
   * voxels included: 1 (the default) is the single-level gather; 1 to 16.
   * GatherFootprint: a ray samples level m from the distance at which a pixel is 2^m /
   * GatherFootprint voxels wide; larger is faster and coarser (docs/benchmarks.md). 0.25 to 64;
   * default 4.
   */
  vtkSetMacro(GatherLevels, int);
  vtkGetMacro(GatherLevels, int);
  vtkSetMacro(GatherFootprint, double);
  vtkGetMacro(GatherFootprint, double);
  ///@}

  ///@{
  /**
   * FrameBufferSize of the elements of level @p level (0: the voxels, where FrameBufferSize
   * applies unless set here). Unset levels (or 0) use FrameBufferSize / 2^level, at least 2:
   * a coarse element sees a coarse scene (the paper: 64, 32, 16).
   */
  void SetLevelFrameBufferSize(int level, int size);
  int GetLevelFrameBufferSize(int level) const;
  void RemoveAllLevelFrameBufferSizes();
  ///@}

  ///@{
  /**
   * Refuse runs whose memory estimate exceeds this many MiB; 0 (the default) means the physical
   * memory available when the run starts.
   */
  vtkSetMacro(MemoryLimit, double);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  /// Settings that trade accuracy for time (globalcube::Accuracy; docs/accuracy.md gives each
  /// preset's measured error and cost).
  enum AccuracyType
  {
    CUSTOM = 0, ///< the properties as set
    DRAFT = 1,
    BALANCED = 2,
    PRECISE = 3,
    REFERENCE = 4
  };

  ///@{
  /**
   * An accuracy preset (CUSTOM, DRAFT, BALANCED, PRECISE or REFERENCE). Any but CUSTOM replaces
   * FrameBufferSize, ConvergenceTolerance, Acceleration, HierarchyLevels, the thresholds, the
   * per-level frame-buffer sizes, FinalGathers, GatherLevels and GatherFootprint with the
   * preset's (the faster presets use the hierarchy on grids of 32 voxels or more along an axis,
   * and the multi-level gather on grids of 64 or more); docs/accuracy.md gives each one's
   * measured error and cost. Default CUSTOM.
   */
  vtkSetMacro(Accuracy, int);
  vtkGetMacro(Accuracy, int);
  ///@}

  ///@{
  /**
   * Whether IncidentRadiation is computed in empty voxels (opacity 0) too. Only voxels that
   * scatter gather during the relaxation; one pass at the end gathers every voxel, or with this
   * off only the non-empty ones, which saves that share of the pass where most of the volume is
   * empty. The output then has a `IncidentRadiationComputed` array (1 where G was computed; 0
   * where it is reported as 0). Default on.
   */
  vtkSetMacro(IncidentRadiationEverywhere, vtkTypeBool);
  vtkGetMacro(IncidentRadiationEverywhere, vtkTypeBool);
  vtkBooleanMacro(IncidentRadiationEverywhere, vtkTypeBool);
  ///@}


  /// The element hierarchy (output port 1).
  vtkMultiBlockDataSet* GetHierarchyOutput();
  /// The convergence log (output port 2).
  vtkTable* GetConvergenceOutput();

  ///@{
  /**
   * The names of the choices of Backend, Device, Acceleration and Accuracy ("OpenGL"; nullptr
   * for a number that is no choice), and the limits of FrameBufferSize, FinalGathers,
   * GatherLevels and GatherFootprint: the
   * vocabulary of Settings.h, which the ParaView panel's XML is tested against.
   */
  static const char* GetBackendName(int backend);
  static const char* GetDeviceName(int device);
  static const char* GetAccelerationName(int acceleration);
  static const char* GetDirectLightName(int directLight);
  static const char* GetAccuracyName(int accuracy);
  static int GetMaximumFrameBufferSize() { return globalcube::limits::MaximumFrameBufferSize; }
  static int GetMaximumFinalGathers() { return globalcube::limits::MaximumFinalGathers; }
  static int GetMaximumGatherLevels() { return globalcube::limits::MaximumGatherLevels; }
  static double GetMaximumGatherFootprint() { return globalcube::limits::MaximumGatherFootprint; }
  ///@}

protected:
  vtkGlobalCubeRadiosity();
  ~vtkGlobalCubeRadiosity() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  std::string CheckProperties() const override;

  int FrameBufferSize = globalcube::defaults::FrameBufferSize;
  double ConvergenceTolerance = globalcube::defaults::ConvergenceTolerance;
  int MaximumIterations = globalcube::defaults::MaximumIterations;
  int Backend = AUTO;
  int Device = AUTO_DEVICE;
  int Acceleration = AUTO_ACCELERATION;
  int DirectLight = AUTO_DIRECT_LIGHT;
  double MemoryLimit = 0.0;
  int HierarchyLevels = globalcube::defaults::HierarchyLevels;
  double EmissionThreshold = globalcube::defaults::EmissionThreshold;
  double OpacityThreshold = globalcube::defaults::OpacityThreshold;
  double RadiosityThreshold = globalcube::defaults::RadiosityThreshold;
  int FinalGathers = globalcube::defaults::FinalGathers;
  int GatherLevels = globalcube::defaults::GatherLevels;
  double GatherFootprint = globalcube::defaults::GatherFootprint;
  int Accuracy = CUSTOM;
  vtkTypeBool IncidentRadiationEverywhere = 1;

private:
  vtkGlobalCubeRadiosity(const vtkGlobalCubeRadiosity&) = delete;
  void operator=(const vtkGlobalCubeRadiosity&) = delete;

  ///@{
  /// The steps of RequestData.
  struct BackendChoice;
  enum class RunOutcome
  {
    Finished,
    Aborted,
    Failed
  };
  globalcube::SolverSettings MakeSettings(const globalcube::Medium& medium) const;
  /// The problems of the run: a non-empty description stops it (collective where divided).
  std::string CheckRunFits(
    const globalcube::Medium& medium, const globalcube::SolverSettings& settings) const;
  std::string ChooseBackend(const globalcube::Medium& medium,
    const globalcube::SolverSettings& settings, BackendChoice& choice);
  RunOutcome Solve(const globalcube::Medium& medium, const globalcube::SolverSettings& settings,
    BackendChoice& backend, globalcube::SolverResult& result);
  vtkGlobalCubeSummary MakeSummary(const globalcube::SolverSettings& settings,
    const BackendChoice& backend, const globalcube::SolverResult& result) const;
  ///@}

  struct PreviousOutputs;
  std::unique_ptr<PreviousOutputs> Previous;
  std::vector<int> LevelFrameBufferSizes;
  /// The accelerated backend (vtkGlobalCubeSweepBackend's override), kept between runs with its
  /// device; null where no module provides one.
  vtkSmartPointer<vtkGlobalCubeSweepBackend> SweepBackend;
};

#endif
