// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGlobalCubeRadiosity.h"

#include "vtkGlobalCubeControllerDistribution.h"
#include "vtkGlobalCubeInputConversion.h"
#include "vtkGlobalCubeSummary.h"

#include "AccuracyPresets.h"
#include "CubeTables.h"
#include "HaarPyramid.h"
#include "HierarchicalSolver.h"
#include "vtkGlobalCubeSweepBackend.h"

#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>
#include <vtksys/SystemInformation.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkGlobalCubeRadiosity);

// The enumerations of the properties are the choices of Settings.h, number for number.
static_assert(vtkGlobalCubeRadiosity::AUTO == static_cast<int>(globalcube::Backend::Auto) &&
    vtkGlobalCubeRadiosity::OPENGL == static_cast<int>(globalcube::Backend::OpenGL) &&
    vtkGlobalCubeRadiosity::CPU == static_cast<int>(globalcube::Backend::CPU) &&
    globalcube::CountChoices<globalcube::Backend>() == 3,
  "BackendType is not globalcube::Backend");
static_assert(vtkGlobalCubeRadiosity::AUTO_DEVICE == static_cast<int>(globalcube::Device::Auto) &&
    vtkGlobalCubeRadiosity::SOFTWARE == static_cast<int>(globalcube::Device::Software) &&
    vtkGlobalCubeRadiosity::GPU == static_cast<int>(globalcube::Device::GPU) &&
    globalcube::CountChoices<globalcube::Device>() == 3,
  "DeviceType is not globalcube::Device");
static_assert(
  vtkGlobalCubeRadiosity::AUTO_ACCELERATION == static_cast<int>(globalcube::Acceleration::Auto) &&
    vtkGlobalCubeRadiosity::JACOBI == static_cast<int>(globalcube::Acceleration::Jacobi) &&
    vtkGlobalCubeRadiosity::KRYLOV == static_cast<int>(globalcube::Acceleration::Krylov) &&
    vtkGlobalCubeRadiosity::DIFFUSION == static_cast<int>(globalcube::Acceleration::Diffusion) &&
    globalcube::CountChoices<globalcube::Acceleration>() == 4,
  "AccelerationType is not globalcube::Acceleration");
static_assert(vtkGlobalCubeRadiosity::AUTO_DIRECT_LIGHT ==
      static_cast<int>(globalcube::DirectLighting::Auto) &&
    vtkGlobalCubeRadiosity::DIRECT_LIGHT_ON == static_cast<int>(globalcube::DirectLighting::On) &&
    vtkGlobalCubeRadiosity::DIRECT_LIGHT_OFF == static_cast<int>(globalcube::DirectLighting::Off) &&
    globalcube::CountChoices<globalcube::DirectLighting>() == 3,
  "DirectLightType is not globalcube::DirectLighting");
static_assert(vtkGlobalCubeRadiosity::CUSTOM == static_cast<int>(globalcube::Accuracy::Custom) &&
    vtkGlobalCubeRadiosity::DRAFT == static_cast<int>(globalcube::Accuracy::Draft) &&
    vtkGlobalCubeRadiosity::BALANCED == static_cast<int>(globalcube::Accuracy::Balanced) &&
    vtkGlobalCubeRadiosity::PRECISE == static_cast<int>(globalcube::Accuracy::Precise) &&
    vtkGlobalCubeRadiosity::REFERENCE == static_cast<int>(globalcube::Accuracy::Reference) &&
    globalcube::CountChoices<globalcube::Accuracy>() == 5,
  "AccuracyType is not globalcube::Accuracy");

/// Where the sweeps run: the accelerated backend's operators, or none for the CPU backend; and why
/// (Backend Auto).
struct vtkGlobalCubeRadiosity::BackendChoice
{
  globalcube::SweepOperatorFactory Accelerated;
  std::string Note;
};

/// Shallow copies of the last complete outputs, restored when a run is aborted.
struct vtkGlobalCubeRadiosity::PreviousOutputs
{
  vtkNew<vtkImageData> Image; ///< of the whole volume
  vtkNew<vtkMultiBlockDataSet> Hierarchy;
  vtkNew<vtkTable> Convergence;
  /// What the last finished run solved: its medium, and the filter's modification time.
  std::unique_ptr<globalcube::Medium> Solved;
  vtkMTimeType FilterTime = 0;
};

namespace
{
/// @p value as a sentence writes it (0.25, 64).
std::string FormatLimit(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

const char* const FaceNames[globalcube::FaceCount] = { "-X", "+X", "-Y", "+Y", "-Z", "+Z" };

bool SameMedium(const globalcube::Medium& a, const globalcube::Medium& b)
{
  return a.GetExtent() == b.GetExtent() && a.GetSpacing() == b.GetSpacing() &&
    a.GetNumberOfChannels() == b.GetNumberOfChannels() && a.Extinction == b.Extinction &&
    a.Albedo == b.Albedo && a.Emission == b.Emission && a.Anisotropy == b.Anisotropy;
}

/// Whether @p output, made from an input, has the points of @p input.
bool SameGeometry(vtkImageData* output, vtkImageData* input)
{
  int a[6];
  int b[6];
  output->GetExtent(a);
  input->GetExtent(b);
  double origin[2][3];
  output->GetOrigin(origin[0]);
  input->GetOrigin(origin[1]);
  return std::equal(a, a + 6, b) && std::equal(origin[0], origin[0] + 3, origin[1]);
}
const char* const ChannelNames[3] = { "R", "G", "B" };

/// "@p name @p value must be Auto (0), OpenGL (1) or CPU (2)" unless @p value is a choice of
/// @p Choice; else empty.
template <typename Choice>
std::string ChoiceProblem(const char* name, int value)
{
  if (globalcube::IsChoice<Choice>(value))
  {
    return std::string();
  }
  const int count = globalcube::CountChoices<Choice>();
  std::string choices;
  for (int choice = 0; choice < count; ++choice)
  {
    choices += choice == 0 ? "" : (choice + 1 == count ? " or " : ", ");
    choices +=
      std::string(globalcube::GetChoiceName<Choice>(choice)) + " (" + std::to_string(choice) + ")";
  }
  return std::string(name) + " " + std::to_string(value) + " must be " + choices;
}

/// @p output: the input with the per-voxel results where the input has its voxels.
void FillImage(vtkImageData* output, vtkImageData* input, const vtkGlobalCubeInputLayout& layout,
  const globalcube::SolverResult& result)
{
  output->ShallowCopy(input);
  vtkDataSetAttributes* attributes = vtkGlobalCubeVoxelAttributes(output, layout);
  const int channels = result.Channels;
  vtkGlobalCubeAddVoxelArray(attributes, "Radiosity", result.Radiosity, channels);
  vtkGlobalCubeAddVoxelArray(
    attributes, "RadiosityFaces", result.Faces, globalcube::FaceCount * channels);
  vtkDataArray* faces = attributes->GetArray("RadiosityFaces");
  for (int f = 0; f < globalcube::FaceCount; ++f)
  {
    for (int c = 0; c < channels; ++c)
    {
      const std::string name =
        channels == 1 ? FaceNames[f] : std::string(FaceNames[f]) + " " + ChannelNames[c];
      faces->SetComponentName(f * channels + c, name.c_str());
    }
  }
  vtkGlobalCubeAddVoxelArray(attributes, "IncidentRadiation", result.IncidentRadiation, channels);
  attributes->SetActiveScalars("IncidentRadiation"); // the light is what the output shows
  vtkGlobalCubeAddVoxelArray(attributes, "AbsorbedPower", result.AbsorbedPowerDensity, channels);
  if (!result.IncidentRadiationComputed.empty())
  {
    vtkGlobalCubeAddVoxelArray(
      attributes, "IncidentRadiationComputed", result.IncidentRadiationComputed, 1);
  }
}

/// The element hierarchy: one image per level, cells of 2^m voxels over the input's voxels.
void FillHierarchy(vtkMultiBlockDataSet* hierarchy, vtkImageData* input,
  const vtkGlobalCubeInputLayout& layout, const globalcube::SolverResult& result)
{
  double bounds[6];
  input->GetBounds(bounds);
  double spacing[3];
  input->GetSpacing(spacing);
  const bool pointVoxels = layout.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  const double corner[3] = { bounds[0] - (pointVoxels ? 0.5 * spacing[0] : 0.0),
    bounds[2] - (pointVoxels ? 0.5 * spacing[1] : 0.0),
    bounds[4] - (pointVoxels ? 0.5 * spacing[2] : 0.0) };
  hierarchy->SetNumberOfBlocks(static_cast<unsigned int>(result.Hierarchy.size()));
  for (std::size_t m = 0; m < result.Hierarchy.size(); ++m)
  {
    const globalcube::HierarchyLevel& cells = result.Hierarchy[m];
    vtkNew<vtkImageData> level;
    level->SetDimensions(cells.Extent[0] + 1, cells.Extent[1] + 1, cells.Extent[2] + 1);
    // The solver's spacing is the medium's (the voxels' edges); the image keeps the input's
    // signs and units by scaling the input's spacing with the cells per voxel.
    level->SetSpacing(spacing[0] * layout.Voxels[0] / cells.Extent[0],
      spacing[1] * layout.Voxels[1] / cells.Extent[1],
      spacing[2] * layout.Voxels[2] / cells.Extent[2]);
    level->SetOrigin(corner);
    const vtkIdType count = static_cast<vtkIdType>(cells.IsLeaf.size());
    vtkNew<vtkUnsignedCharArray> isLeaf;
    isLeaf->SetName("IsLeaf");
    isLeaf->SetNumberOfTuples(count);
    std::copy(cells.IsLeaf.begin(), cells.IsLeaf.end(), isLeaf->GetPointer(0));
    vtkNew<vtkUnsignedCharArray> refinedBy;
    refinedBy->SetName("RefinedBy");
    refinedBy->SetNumberOfTuples(count);
    std::copy(cells.RefinedBy.begin(), cells.RefinedBy.end(), refinedBy->GetPointer(0));
    level->GetCellData()->AddArray(isLeaf);
    level->GetCellData()->AddArray(refinedBy);
    vtkGlobalCubeAddVoxelArray(level->GetCellData(), "Radiosity", cells.Radiosity, result.Channels);
    hierarchy->SetBlock(static_cast<unsigned int>(m), level);
    hierarchy->GetMetaData(static_cast<unsigned int>(m))
      ->Set(vtkCompositeDataSet::NAME(), ("Level " + std::to_string(m)).c_str());
  }
}
} // namespace

vtkGlobalCubeRadiosity::vtkGlobalCubeRadiosity()
  : Previous(new PreviousOutputs)
{
  this->SetNumberOfOutputPorts(3);
}

vtkGlobalCubeRadiosity::~vtkGlobalCubeRadiosity() = default;

void vtkGlobalCubeRadiosity::SetLevelFrameBufferSize(int level, int size)
{
  if (level < 0 || size < 0)
  {
    vtkErrorMacro(<< "SetLevelFrameBufferSize(" << level << ", " << size
                  << "): the level and the size must not be negative");
    return;
  }
  if (this->GetLevelFrameBufferSize(level) == size)
  {
    return;
  }
  if (static_cast<std::size_t>(level) >= this->LevelFrameBufferSizes.size())
  {
    this->LevelFrameBufferSizes.resize(level + 1, 0);
  }
  this->LevelFrameBufferSizes[level] = size;
  this->Modified();
}

int vtkGlobalCubeRadiosity::GetLevelFrameBufferSize(int level) const
{
  return level >= 0 && static_cast<std::size_t>(level) < this->LevelFrameBufferSizes.size()
    ? this->LevelFrameBufferSizes[level]
    : 0;
}

void vtkGlobalCubeRadiosity::RemoveAllLevelFrameBufferSizes()
{
  if (!this->LevelFrameBufferSizes.empty())
  {
    this->LevelFrameBufferSizes.clear();
    this->Modified();
  }
}

vtkMultiBlockDataSet* vtkGlobalCubeRadiosity::GetHierarchyOutput()
{
  return vtkMultiBlockDataSet::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTable* vtkGlobalCubeRadiosity::GetConvergenceOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}

int vtkGlobalCubeRadiosity::FillOutputPortInformation(int port, vtkInformation* info)
{
  switch (port)
  {
    case 0:
      info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
      return 1;
    case 1:
      info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMultiBlockDataSet");
      return 1;
    case 2:
      info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
      return 1;
    default:
      return 0;
  }
}

std::string vtkGlobalCubeRadiosity::CheckProperties() const
{
  const auto finiteNonNegative = [](double value) { return std::isfinite(value) && value >= 0.0; };
  using namespace globalcube::limits;
  const std::string frameBufferRange = "between " + std::to_string(MinimumFrameBufferSize) +
    " and " + std::to_string(MaximumFrameBufferSize);
  for (const std::string& problem : { RangeProblem("FrameBufferSize", this->FrameBufferSize,
                                        this->FrameBufferSize >= MinimumFrameBufferSize &&
                                          this->FrameBufferSize <= MaximumFrameBufferSize,
                                        frameBufferRange),
         RangeProblem("ConvergenceTolerance", this->ConvergenceTolerance,
           this->ConvergenceTolerance > 0.0 && this->ConvergenceTolerance < 1.0, "in (0, 1)"),
         RangeProblem(
           "MaximumIterations", this->MaximumIterations, this->MaximumIterations >= 1, ">= 1"),
         ChoiceProblem<globalcube::Backend>("Backend", this->Backend),
         ChoiceProblem<globalcube::Device>("Device", this->Device),
         ChoiceProblem<globalcube::Acceleration>("Acceleration", this->Acceleration),
         ChoiceProblem<globalcube::DirectLighting>("DirectLight", this->DirectLight),
         RangeProblem("HierarchyLevels", this->HierarchyLevels, this->HierarchyLevels >= 0, ">= 0"),
         RangeProblem("EmissionThreshold", this->EmissionThreshold,
           finiteNonNegative(this->EmissionThreshold), "finite and >= 0"),
         RangeProblem("OpacityThreshold", this->OpacityThreshold,
           finiteNonNegative(this->OpacityThreshold), "finite and >= 0"),
         RangeProblem("RadiosityThreshold", this->RadiosityThreshold,
           finiteNonNegative(this->RadiosityThreshold), "finite and >= 0"),
         RangeProblem("FinalGathers", this->FinalGathers,
           this->FinalGathers >= MinimumFinalGathers && this->FinalGathers <= MaximumFinalGathers,
           "between " + std::to_string(MinimumFinalGathers) + " and " +
             std::to_string(MaximumFinalGathers)),
         RangeProblem("GatherLevels", this->GatherLevels,
           this->GatherLevels >= MinimumGatherLevels && this->GatherLevels <= MaximumGatherLevels,
           "between " + std::to_string(MinimumGatherLevels) + " and " +
             std::to_string(MaximumGatherLevels)),
         RangeProblem("GatherFootprint", this->GatherFootprint,
           this->GatherFootprint >= MinimumGatherFootprint &&
             this->GatherFootprint <= MaximumGatherFootprint,
           "between " + FormatLimit(MinimumGatherFootprint) + " and " +
             FormatLimit(MaximumGatherFootprint)),
         RangeProblem("MemoryLimit", this->MemoryLimit, finiteNonNegative(this->MemoryLimit),
           "finite and >= 0 (0: the available memory)"),
         ChoiceProblem<globalcube::Accuracy>("Accuracy", this->Accuracy),
         this->Superclass::CheckProperties() })
  {
    if (!problem.empty())
    {
      return problem;
    }
  }
  for (std::size_t level = 0; level < this->LevelFrameBufferSizes.size(); ++level)
  {
    if (this->LevelFrameBufferSizes[level] > MaximumFrameBufferSize)
    {
      return "the FrameBufferSize of level " + std::to_string(level) + ", " +
        std::to_string(this->LevelFrameBufferSizes[level]) + ", must be at most " +
        std::to_string(MaximumFrameBufferSize);
    }
  }
  return std::string();
}

int vtkGlobalCubeRadiosity::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkMultiBlockDataSet* hierarchy = vtkMultiBlockDataSet::GetData(outputVector, 1);
  vtkTable* convergence = vtkTable::GetData(outputVector, 2);
  // Bad input leaves empty outputs (the previous run's active scalars array would remain).
  output->Initialize();
  hierarchy->Initialize();
  convergence->Initialize();

  globalcube::Medium medium;
  vtkGlobalCubeInputLayout layout;
  if (!this->ReadMedium(inputVector, medium, layout))
  {
    return 0;
  }
  if (this->Previous->FilterTime == this->GetMTime() && this->Previous->Solved &&
    SameMedium(*this->Previous->Solved, medium) && SameGeometry(this->Previous->Image, input))
  {
    // The last run's answer, for the piece asked for now: a parallel pipeline executes its
    // sources again for each output port, with the same data.
    output->ShallowCopy(this->Previous->Image);
    KeepRequestedPiece(output, outputVector);
    hierarchy->ShallowCopy(this->Previous->Hierarchy);
    convergence->ShallowCopy(this->Previous->Convergence);
    return 1;
  }
  globalcube::SolverSettings settings = this->MakeSettings(medium);
  const std::unique_ptr<vtkGlobalCubeControllerDistribution> processes = this->MakeDistribution();
  settings.Processes = processes.get();
  BackendChoice backend;
  std::string problem = this->CheckRunFits(medium, settings);
  if (problem.empty())
  {
    problem = this->ChooseBackend(medium, settings, backend);
  }
  // Divided, no process goes on alone: a problem on any stops all, and all run one backend.
  problem = this->AgreeOnProblem(problem);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  if (processes)
  {
    std::vector<double> cpu = { backend.Accelerated ? 0.0 : 1.0 };
    processes->AllReduceMaximum(cpu);
    if (cpu[0] > 0.0 && backend.Accelerated)
    {
      backend.Accelerated = nullptr;
      backend.Note = "Auto: another process cannot run OpenGL, and all run one backend";
    }
  }
  globalcube::SolverResult result;
  switch (this->Solve(medium, settings, backend, result))
  {
    case RunOutcome::Failed:
      return 0;
    case RunOutcome::Aborted:
      output->ShallowCopy(this->Previous->Image);
      KeepRequestedPiece(output, outputVector);
      hierarchy->ShallowCopy(this->Previous->Hierarchy);
      convergence->ShallowCopy(this->Previous->Convergence);
      return 1;
    case RunOutcome::Finished:
      break;
  }
  FillImage(output, input, layout, result);
  this->MakeSummary(settings, backend, result).AddToFieldData(output->GetFieldData());
  FillHierarchy(hierarchy, input, layout, result);
  vtkGlobalCubeSummary::FillConvergenceTable(convergence, result);

  this->Previous->Image->ShallowCopy(output);
  this->Previous->Hierarchy->ShallowCopy(hierarchy);
  this->Previous->Convergence->ShallowCopy(convergence);
  this->Previous->Solved = std::make_unique<globalcube::Medium>(std::move(medium));
  this->Previous->FilterTime = this->GetMTime();
  KeepRequestedPiece(output, outputVector);
  return 1;
}

globalcube::SolverSettings vtkGlobalCubeRadiosity::MakeSettings(
  const globalcube::Medium& medium) const
{
  globalcube::SolverSettings settings;
  settings.FrameBufferSize = this->FrameBufferSize;
  settings.ConvergenceTolerance = this->ConvergenceTolerance;
  settings.MaximumIterations = this->MaximumIterations;
  settings.NumberOfThreads = this->NumberOfThreads;
  settings.Acceleration = static_cast<globalcube::Acceleration>(this->Acceleration);
  settings.DirectLight = static_cast<globalcube::DirectLighting>(this->DirectLight);
  settings.HierarchyLevels = this->HierarchyLevels;
  settings.EmissionThreshold = this->EmissionThreshold;
  settings.OpacityThreshold = this->OpacityThreshold;
  settings.RadiosityThreshold = this->RadiosityThreshold;
  settings.LevelFrameBufferSizes = this->LevelFrameBufferSizes;
  settings.FinalGathers = this->FinalGathers;
  settings.GatherLevels = this->GatherLevels;
  settings.GatherFootprint = this->GatherFootprint;
  settings.IncidentRadiationEverywhere = this->IncidentRadiationEverywhere != 0;
  return globalcube::ApplyAccuracy(
    static_cast<globalcube::Accuracy>(this->Accuracy), medium, settings);
}

std::string vtkGlobalCubeRadiosity::CheckRunFits(
  const globalcube::Medium& medium, const globalcube::SolverSettings& settings) const
{
  const int maximumLevels = globalcube::HaarPyramid::GetMaximumLevels(medium.GetExtent());
  if (settings.HierarchyLevels > maximumLevels)
  {
    return "HierarchyLevels " + std::to_string(settings.HierarchyLevels) + " is more than the " +
      std::to_string(maximumLevels) + " levels a grid of " +
      std::to_string(medium.GetExtent()[0]) + " x " + std::to_string(medium.GetExtent()[1]) +
      " x " + std::to_string(medium.GetExtent()[2]) + " voxels has";
  }
  // Every process holds the whole run (docs/method.md, "Divided among processes").
  const double estimateMiB =
    static_cast<double>(globalcube::HierarchicalSolver::EstimateMemory(medium, settings)) /
    1048576.0;
  const int sharing = this->CountProcessesOnThisHost();
  double limitMiB = this->MemoryLimit;
  if (limitMiB <= 0.0)
  {
    vtksys::SystemInformation system;
    system.RunMemoryCheck(); // the memory figures are only filled in by this query
    limitMiB = static_cast<double>(system.GetAvailablePhysicalMemory()) / sharing;
  }
  if (estimateMiB > limitMiB)
  {
    std::ostringstream problem;
    problem << "the run needs an estimated " << estimateMiB << " MiB"
            << (settings.Processes ? " on each process" : "") << " for "
            << medium.GetNumberOfVoxels() << " voxels at FrameBufferSize "
            << settings.FrameBufferSize << ", more than the " << limitMiB
            << " MiB allowed (MemoryLimit, or the available memory"
            << (sharing > 1 ? " shared by the " + std::to_string(sharing) +
                   " processes on this host"
                            : std::string())
            << ")";
    return problem.str();
  }
  return std::string();
}

std::string vtkGlobalCubeRadiosity::ChooseBackend(const globalcube::Medium& medium,
  const globalcube::SolverSettings& settings, BackendChoice& choice)
{
  if (this->Backend == CPU)
  {
    return std::string();
  }
  if (!this->SweepBackend)
  {
    this->SweepBackend.TakeReference(vtkGlobalCubeSweepBackend::New());
  }
  std::string unsupported = "no accelerated backend is linked (GlobalCube::BackendOpenGL)";
  if (this->SweepBackend)
  {
    this->SweepBackend->SetDevice(this->Device);
    unsupported = this->SweepBackend->CheckSupport(
      medium.GetExtent(), medium.GetNumberOfChannels(), settings.FrameBufferSize);
  }
  if (!unsupported.empty() && this->Backend == OPENGL)
  {
    return "Backend OpenGL: " + unsupported;
  }
  if (!unsupported.empty())
  {
    // Information, not a warning: Auto runs where it can, and the summary says why.
    choice.Note = "Auto: " + unsupported;
  }
  else if (this->Backend == AUTO && !this->SweepBackend->IsHardware())
  {
    choice.Note = "Auto: the only OpenGL context is Mesa's software renderer, slower than the "
                  "CPU backend on the same cores";
  }
  else
  {
    choice.Accelerated = this->SweepBackend->GetSweepFactory();
  }
  return std::string();
}

vtkGlobalCubeRadiosity::RunOutcome vtkGlobalCubeRadiosity::Solve(const globalcube::Medium& medium,
  const globalcube::SolverSettings& settings, BackendChoice& backend,
  globalcube::SolverResult& result)
{
  const globalcube::HierarchicalSolver solver(medium, settings);
  // The solvers estimate how many sweeps are left; the bar only moves forward.
  double shown = 0.0;
  const auto progress = [this, &shown](double fraction)
  {
    shown = std::max(shown, fraction);
    this->UpdateProgress(shown);
    // GetAbortExecute, not CheckAbort: CheckAbort makes the executive clear the output, and an
    // aborted run must keep the previous one.
    return !this->GetAbortExecute();
  };
  bool finished = false;
  try
  {
    finished = solver.Solve(result, progress, backend.Accelerated);
  }
  catch (const std::runtime_error& failure)
  {
    if (this->Backend == OPENGL)
    {
      vtkErrorMacro(<< "Backend OpenGL: " << failure.what());
      return RunOutcome::Failed;
    }
    vtkWarningMacro(<< "Backend Auto runs the CPU backend: " << failure.what());
    backend.Note = std::string("Auto: ") + failure.what();
    finished = solver.Solve(result, progress);
  }
  return finished ? RunOutcome::Finished : RunOutcome::Aborted;
}

vtkGlobalCubeSummary vtkGlobalCubeRadiosity::MakeSummary(const globalcube::SolverSettings& settings,
  const BackendChoice& backend, const globalcube::SolverResult& result) const
{
  vtkGlobalCubeSummary summary;
  const bool ranOpenGL = result.Device.rfind("OpenGL", 0) == 0;
  summary.Backend = ranOpenGL ? "OpenGL" : "CPU";
  summary.BackendChoice = backend.Note;
  summary.Device =
    ranOpenGL ? result.Device : vtkGlobalCubeSummary::DescribeCPU(this->NumberOfThreads);
  summary.Effects = result.Effects;
  summary.Accuracy = globalcube::GetChoiceToken(static_cast<globalcube::Accuracy>(this->Accuracy));
  summary.FrameBufferSize = settings.FrameBufferSize;
  summary.GatherLevels = settings.GatherLevels;
  summary.GatherFootprint = settings.GatherFootprint;
  summary.ConvergenceTolerance = settings.ConvergenceTolerance;
  summary.Processes = settings.Processes ? settings.Processes->GetNumberOfProcesses() : 1;
  summary.SetFromResult(result);
  return summary;
}

const char* vtkGlobalCubeRadiosity::GetBackendName(int backend)
{
  return globalcube::GetChoiceName<globalcube::Backend>(backend);
}

const char* vtkGlobalCubeRadiosity::GetDeviceName(int device)
{
  return globalcube::GetChoiceName<globalcube::Device>(device);
}

const char* vtkGlobalCubeRadiosity::GetAccelerationName(int acceleration)
{
  return globalcube::GetChoiceName<globalcube::Acceleration>(acceleration);
}

const char* vtkGlobalCubeRadiosity::GetDirectLightName(int directLight)
{
  return globalcube::GetChoiceName<globalcube::DirectLighting>(directLight);
}

const char* vtkGlobalCubeRadiosity::GetAccuracyName(int accuracy)
{
  return globalcube::GetChoiceName<globalcube::Accuracy>(accuracy);
}

void vtkGlobalCubeRadiosity::PrintSelf(ostream& os, vtkIndent indent)
{
  // A property set out of range prints as its number: CheckProperties refuses it at the next run.
  const auto name = [](const char* known, int value)
  { return known ? std::string(known) : "(invalid: " + std::to_string(value) + ")"; };
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FrameBufferSize: " << this->FrameBufferSize << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "Backend: " << name(GetBackendName(this->Backend), this->Backend) << "\n";
  os << indent << "Device: " << name(GetDeviceName(this->Device), this->Device) << "\n";
  os << indent
     << "Acceleration: " << name(GetAccelerationName(this->Acceleration), this->Acceleration)
     << "\n";
  os << indent
     << "DirectLight: " << name(GetDirectLightName(this->DirectLight), this->DirectLight) << "\n";
  os << indent << "Accuracy: " << name(GetAccuracyName(this->Accuracy), this->Accuracy) << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
  os << indent << "HierarchyLevels: " << this->HierarchyLevels << "\n";
  os << indent << "EmissionThreshold: " << this->EmissionThreshold << "\n";
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "RadiosityThreshold: " << this->RadiosityThreshold << "\n";
  os << indent << "GatherLevels: " << this->GatherLevels << "\n";
  os << indent << "GatherFootprint: " << this->GatherFootprint << "\n";
  os << indent << "FinalGathers: " << this->FinalGathers << "\n";
  os << indent << "LevelFrameBufferSizes:";
  for (int size : this->LevelFrameBufferSizes)
  {
    os << " " << size;
  }
  os << "\n";
  os << indent << "IncidentRadiationEverywhere: " << this->IncidentRadiationEverywhere << "\n";
}
