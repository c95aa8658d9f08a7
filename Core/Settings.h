// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Settings.h
 * The vocabulary of the solver's settings: every enumerated choice with its names, the limits and
 * the defaults. The filter (its properties, CheckProperties and PrintSelf), the command line, the
 * studies and the ParaView panel read them from here (a test compares the panel's XML with them),
 * so that a name or a limit is written once.
 *
 * Each choice has a name (what PrintSelf prints and the ParaView panel shows: "OpenGL") and a
 * token, its lower-case form (what the command line takes and the run summary records: "opengl").
 */
#ifndef globalcube_Settings_h
#define globalcube_Settings_h

#include <array>
#include <cctype>
#include <cstddef>
#include <string>

namespace globalcube
{

/// Where the global cube's sweeps run.
enum class Backend
{
  Auto,   ///< an accelerated backend on a GPU, else the CPU
  OpenGL, ///< the OpenGL backend, on whatever device it gets
  CPU     ///< exact voxel traversal with vtkSMPTools threads
};

/// Where an accelerated backend's device comes from.
enum class Device
{
  Auto,     ///< a GPU where there is one, else the software renderer
  Software, ///< Mesa's llvmpipe on the CPU's cores
  GPU       ///< a GPU (an error where there is none)
};

/// How the relaxation converges.
enum class Acceleration
{
  Auto,     ///< Jacobi while it converges fast, then Diffusion
  Jacobi,   ///< plain sweeps (paper eq. 21): the error shrinks by about the albedo per sweep
  Krylov,   ///< GMRES with the sweep as its operator
  Diffusion ///< GMRES preconditioned by diffusion synthetic acceleration
};

/// Whether the light straight from the emitters is computed by rays aimed at them (DirectLight.h).
enum class DirectLighting
{
  Auto, ///< where the emission is compact (the effects analysis, Effects.h)
  On,
  Off ///< the global cube gathers the emitters too
};

/// Settings that trade accuracy for time (AccuracyPresets.h).
enum class Accuracy
{
  Custom, ///< the settings as set
  Draft,
  Balanced,
  Precise,
  Reference
};

/// The names of an enumerated setting, in the order of its values.
template <typename Choice>
struct ChoiceNames;

template <>
struct ChoiceNames<Backend>
{
  static constexpr std::array<const char*, 3> Names = { "Auto", "OpenGL", "CPU" };
};

template <>
struct ChoiceNames<Device>
{
  static constexpr std::array<const char*, 3> Names = { "Auto", "Software", "GPU" };
};

template <>
struct ChoiceNames<Acceleration>
{
  static constexpr std::array<const char*, 4> Names = { "Auto", "Jacobi", "Krylov", "Diffusion" };
};

template <>
struct ChoiceNames<DirectLighting>
{
  static constexpr std::array<const char*, 3> Names = { "Auto", "On", "Off" };
};

template <>
struct ChoiceNames<Accuracy>
{
  static constexpr std::array<const char*, 5> Names = { "Custom", "Draft", "Balanced", "Precise",
    "Reference" };
};

/// How many choices @p Choice has.
template <typename Choice>
constexpr int CountChoices()
{
  return static_cast<int>(ChoiceNames<Choice>::Names.size());
}

/// Whether @p value is the number of a choice of @p Choice.
template <typename Choice>
constexpr bool IsChoice(int value)
{
  return value >= 0 && value < CountChoices<Choice>();
}

/// The name of choice number @p value, or nullptr where there is none.
template <typename Choice>
const char* GetChoiceName(int value)
{
  return IsChoice<Choice>(value) ? ChoiceNames<Choice>::Names[static_cast<std::size_t>(value)]
                                 : nullptr;
}

template <typename Choice>
const char* GetChoiceName(Choice choice)
{
  return GetChoiceName<Choice>(static_cast<int>(choice));
}

/// The token (lower-case name) of @p choice.
template <typename Choice>
std::string GetChoiceToken(Choice choice)
{
  std::string token = GetChoiceName(choice);
  for (char& c : token)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return token;
}

/// The choice whose name or token is @p text (case-insensitive); false where there is none.
template <typename Choice>
bool ParseChoice(const std::string& text, Choice& choice)
{
  for (int value = 0; value < CountChoices<Choice>(); ++value)
  {
    const std::string name = ChoiceNames<Choice>::Names[static_cast<std::size_t>(value)];
    bool same = name.size() == text.size();
    for (std::size_t n = 0; same && n < name.size(); ++n)
    {
      same = std::tolower(static_cast<unsigned char>(name[n])) ==
        std::tolower(static_cast<unsigned char>(text[n]));
    }
    if (same)
    {
      choice = static_cast<Choice>(value);
      return true;
    }
  }
  return false;
}

/// The tokens of @p Choice as a sentence lists them ("auto, opengl or cpu").
template <typename Choice>
std::string ListChoiceTokens()
{
  std::string list;
  const int count = CountChoices<Choice>();
  for (int value = 0; value < count; ++value)
  {
    list += value == 0 ? "" : (value + 1 == count ? " or " : ", ");
    list += GetChoiceToken(static_cast<Choice>(value));
  }
  return list;
}

/// The limits of the numeric settings.
namespace limits
{
/// R: a face of the global cube has R x R pixels (a render target's edge on every device).
constexpr int MinimumFrameBufferSize = 1;
constexpr int MaximumFrameBufferSize = 1024;
/// Final gathers after a hierarchical run.
constexpr int MinimumFinalGathers = 1;
constexpr int MaximumFinalGathers = 100;
/// Levels of cells the multi-level gather samples, the voxels counted (GatherPyramid.h).
constexpr int MinimumGatherLevels = 1;
constexpr int MaximumGatherLevels = 16;
/// Pixel footprints per coarse cell where a ray starts to sample it.
constexpr double MinimumGatherFootprint = 0.25;
constexpr double MaximumGatherFootprint = 64.0;
/// Voxels along an axis of a procedural scene.
constexpr int MaximumSceneSize = 1024;
} // namespace limits

/// The defaults of the numeric settings (the Precise preset's, flat).
namespace defaults
{
constexpr int FrameBufferSize = 16;
constexpr double ConvergenceTolerance = 1e-4;
constexpr int MaximumIterations = 1000;
constexpr int HierarchyLevels = 0;
constexpr double EmissionThreshold = 0.05;
constexpr double OpacityThreshold = 0.05;
constexpr double RadiosityThreshold = 0.05;
constexpr int FinalGathers = 2;
constexpr int KrylovDimension = 20;
constexpr int GatherLevels = 1;
constexpr double GatherFootprint = 4.0;
} // namespace defaults

} // namespace globalcube

#endif
