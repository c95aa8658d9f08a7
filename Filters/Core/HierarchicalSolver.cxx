// SPDX-License-Identifier: BSD-3-Clause
#include "HierarchicalSolver.h"

#include "CellModel.h"
#include "CpuSweep.h"
#include "CubeTables.h"
#include "HaarPyramid.h"
#include "MediumHierarchy.h"
#include "PhaseTables.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace globalcube
{
namespace
{
using Clock = std::chrono::steady_clock;

/// What a cell of a level is.
enum CellState : std::uint8_t
{
  Covered = 0, ///< inside a coarser leaf
  Leaf = 1,    ///< a receiving element
  Split = 2    ///< refined: its children are leaves or split
};

/// Faces darker than this fraction of the brightest converge in absolute terms (TakeOutputs).
constexpr float DarkFaces = 1e-6f;

enum Oracle : std::uint8_t
{
  StaticOracle = 1,
  DynamicOracle = 2
};

/// One level of the octree: its grid, the discretisation there and the state of its cells.
struct Level
{
  Level(const Medium& medium, int resolution)
    : TheMedium(medium)
    , Tables(resolution, medium.GetSpacing(), medium.GetExtent())
    , Phase(Tables)
    , Cell(Tables, &Phase)
  {
    this->Phase.Prepare(medium.Anisotropy);
    const std::size_t cells = medium.GetNumberOfVoxels();
    const std::size_t values = cells * medium.GetNumberOfChannels();
    this->State.assign(cells, Covered);
    this->RefinedBy.assign(cells, 0);
    this->Faces.assign(values * FaceCount, 0.0f);
    this->Radiosity.assign(values, 0.0f);
    this->IncidentRadiation.assign(values, 0.0f);
    this->AbsorbedPowerDensity.assign(values, 0.0f);
    this->Emitted.assign(values, 0.0);
    this->Absorbed.assign(values, 0.0);
    this->Escaped.assign(values, 0.0);
  }

  const Medium& TheMedium;
  const CubeTables Tables;
  PhaseTables Phase;
  const CellModel Cell;
  std::unique_ptr<SweepOperator> Operator; ///< made when the level first has leaves
  std::vector<std::uint8_t> State;
  std::vector<std::uint8_t> RefinedBy;
  std::vector<std::size_t> Leaves; ///< ascending
  /// The face values the level's receivers gather: the leaves' own, averaged over split cells
  /// and repeated in covered ones. [(cell * FaceCount + face) * channels + channel].
  std::vector<float> Faces;
  /// Per cell and channel, kept like Faces.
  std::vector<float> Radiosity;
  std::vector<float> IncidentRadiation;
  std::vector<float> AbsorbedPowerDensity;
  /// The energy tallies of the leaves' last update (meaningful at leaves only).
  std::vector<double> Emitted;
  std::vector<double> Absorbed;
  std::vector<double> Escaped;
};

/// The octree of one run and its relaxation.
class Hierarchy
{
public:
  Hierarchy(const Medium& medium, const SolverSettings& settings,
    const FlatSolver::ProgressCallback& progress, const SweepOperatorFactory& factory)
    : Settings(settings)
    , Progress(progress)
    , Factory(factory)
    , Media(medium, settings.HierarchyLevels)
    , Channels(medium.GetNumberOfChannels())
  {
    for (int m = 0; m <= settings.HierarchyLevels; ++m)
    {
      this->Levels.push_back(std::unique_ptr<Level>(
        new Level(this->Media.GetMedium(m), settings.GetLevelFrameBufferSize(m))));
    }
    Level& top = *this->Levels.back();
    std::fill(top.State.begin(), top.State.end(), Leaf);
    EmissionFaces(top.TheMedium, top.Cell, top.Faces);
    this->CollectLeaves();
    this->Synchronise();
  }

  bool Run(SolverResult& result)
  {
    const Clock::time_point start = Clock::now();
    const int top = this->Settings.HierarchyLevels;
    bool converged = true;
    for (int stage = top; stage >= 0; --stage)
    {
      if (stage < top)
      {
        this->Refine(stage);
        this->Synchronise();
      }
      int steps = 0;
      double update = INFINITY;
      for (;;)
      {
        if (!this->Relax(stage, steps, update))
        {
          return false;
        }
        ++steps;
        const bool refined = stage < top && this->Refine(stage) > 0;
        this->Synchronise();
        if (update < this->Settings.ConvergenceTolerance && !refined)
        {
          break;
        }
        if (steps >= this->Settings.MaximumIterations)
        {
          converged = false;
          break;
        }
      }
      this->Residual = update;
    }
    this->Finish(result, converged);
    result.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return true;
  }

private:
  /// One Jacobi step: every leaf of every level gathers from the synchronised faces.
  bool Relax(int stage, int stageSteps, double& maxUpdate)
  {
    const Clock::time_point stepStart = Clock::now();
    RelaxationStep row;
    row.Level = stage;
    row.Step = stageSteps + 1;
    maxUpdate = 0.0;
    const int top = this->Settings.HierarchyLevels;
    const double stageDone = top - stage;
    const double stepShare = 1.0 / (stageSteps + 4.0); // the stage's length is not known
    const double stepDone = std::min(0.95, stageSteps * stepShare);
    std::size_t swept = 0;
    float brightest = 0.0f;
    for (const auto& level : this->Levels)
    {
      for (std::size_t cell : level->Leaves)
      {
        const auto faces = level->Faces.begin() + cell * FaceCount * this->Channels;
        brightest = std::max(brightest, *std::max_element(faces, faces + FaceCount * this->Channels));
      }
    }
    for (int m = stage; m <= top; ++m)
    {
      Level& level = *this->Levels[m];
      if (level.Leaves.empty())
      {
        continue;
      }
      if (!level.Operator)
      {
        const SweepContext context = { level.TheMedium, level.Tables, level.Phase, level.Cell };
        level.Operator = this->Factory ? this->Factory(context) : MakeCpuSweep(context);
      }
      const double levelShare = static_cast<double>(level.Leaves.size()) / this->LeafCount;
      const double before = static_cast<double>(swept) / this->LeafCount;
      const auto progress = [&](double fraction)
      {
        const double step = stepDone + stepShare * (before + levelShare * fraction);
        return !this->Progress ||
          this->Progress(std::min(0.99, (stageDone + std::min(0.99, step)) / (top + 1)));
      };
      SweepTally tally;
      level.Operator->SetReceivers(level.Leaves);
      level.Operator->LoadFaces(level.Faces);
      if (!level.Operator->Sweep(progress, tally))
      {
        return false;
      }
      level.Operator->StoreOutputs(this->Outputs);
      maxUpdate = std::max(maxUpdate, this->TakeOutputs(level, brightest));
      swept += level.Leaves.size();
      row.Elements += level.Leaves.size();
      row.Rays += level.Leaves.size() * static_cast<std::size_t>(level.Tables.GetNumberOfPixels());
      row.VoxelSteps += tally.VoxelSteps;
    }
    row.Seconds = std::chrono::duration<double>(Clock::now() - stepStart).count();
    row.MaxUpdate = maxUpdate;
    this->Steps.push_back(row);
    return true;
  }

  /**
   * The leaves' new values from the level's sweep; returns their largest relative face update.
   * Relative to the face value, but to no less than DarkFaces times the brightest face: a
   * refinement leaves light inside opaque or shadowed children that then decays towards 0
   * geometrically, with a relative change that never gets small.
   */
  double TakeOutputs(Level& level, float brightest)
  {
    const int channels = this->Channels;
    const float floor = DarkFaces * brightest;
    double maxUpdate = 0.0;
    for (std::size_t cell : level.Leaves)
    {
      for (int n = 0; n < FaceCount * channels; ++n)
      {
        const std::size_t index = cell * FaceCount * channels + n;
        const float value = this->Outputs.Faces[index];
        const float scale = std::max(value, floor);
        if (scale > 0.0f)
        {
          maxUpdate = std::max(maxUpdate,
            static_cast<double>(std::fabs(value - level.Faces[index]) / scale));
        }
        level.Faces[index] = value;
      }
      for (int c = 0; c < channels; ++c)
      {
        const std::size_t n = cell * channels + c;
        level.Radiosity[n] = this->Outputs.Radiosity[n];
        level.IncidentRadiation[n] = this->Outputs.IncidentRadiation[n];
        level.AbsorbedPowerDensity[n] = this->Outputs.AbsorbedPowerDensity[n];
        level.Emitted[n] = this->Outputs.Emitted[n];
        level.Absorbed[n] = this->Outputs.Absorbed[n];
        level.Escaped[n] = this->Outputs.Escaped[n];
      }
    }
    return maxUpdate;
  }

  /// Visits every child of @p cell at level @p m >= 1: visit(child index, child offset bits).
  template <typename Visit>
  void ForEachChild(int m, std::size_t cell, Visit&& visit) const
  {
    const std::array<int, 3>& coarse = this->Levels[m]->TheMedium.GetExtent();
    const std::array<int, 3>& fine = this->Levels[m - 1]->TheMedium.GetExtent();
    const int i = static_cast<int>(cell % coarse[0]);
    const int j = static_cast<int>((cell / coarse[0]) % coarse[1]);
    const int k = static_cast<int>(cell / (static_cast<std::size_t>(coarse[0]) * coarse[1]));
    for (int offset = 0; offset < 8; ++offset)
    {
      const int x = 2 * i + (offset & 1);
      const int y = 2 * j + ((offset >> 1) & 1);
      const int z = 2 * k + ((offset >> 2) & 1);
      if (x < fine[0] && y < fine[1] && z < fine[2])
      {
        visit((static_cast<std::size_t>(z) * fine[1] + y) * fine[0] + x, offset);
      }
    }
  }

  /**
   * Whether a child at @p offset lies on the side of its parent that face @p face looks out of
   * (a parent with one child along the face's axis has it on both sides).
   */
  bool OnParentFace(int m, std::size_t parent, int offset, int face) const
  {
    const int axis = face / 2;
    const bool plus = face % 2 == 1;
    const bool high = (offset >> axis) & 1;
    if (high)
    {
      return plus;
    }
    const std::array<int, 3>& coarse = this->Levels[m]->TheMedium.GetExtent();
    const std::array<int, 3>& fine = this->Levels[m - 1]->TheMedium.GetExtent();
    const int index[3] = { static_cast<int>(parent % coarse[0]),
      static_cast<int>((parent / coarse[0]) % coarse[1]),
      static_cast<int>(parent / (static_cast<std::size_t>(coarse[0]) * coarse[1])) };
    return !plus || 2 * index[axis] + 1 >= fine[axis];
  }

  /**
   * Averages the faces of split cells from their children (a face of the parent from the faces of
   * the children on that side: the light that leaves the parent there), level by level upwards,
   * then repeats every leaf's values in the cells it covers, downwards.
   */
  void Synchronise()
  {
    const int channels = this->Channels;
    const int top = this->Settings.HierarchyLevels;
    for (int m = 1; m <= top; ++m)
    {
      Level& level = *this->Levels[m];
      const Level& finer = *this->Levels[m - 1];
      for (std::size_t cell = 0; cell < level.State.size(); ++cell)
      {
        if (level.State[cell] != Split)
        {
          continue;
        }
        double faces[FaceCount * 3] = {};
        int onFace[FaceCount] = {};
        double means[3][3] = {};
        int children = 0;
        this->ForEachChild(m, cell,
          [&](std::size_t child, int offset)
          {
            ++children;
            for (int f = 0; f < FaceCount; ++f)
            {
              if (!this->OnParentFace(m, cell, offset, f))
              {
                continue;
              }
              ++onFace[f];
              for (int c = 0; c < channels; ++c)
              {
                faces[f * channels + c] += finer.Faces[(child * FaceCount + f) * channels + c];
              }
            }
            for (int c = 0; c < channels; ++c)
            {
              means[0][c] += finer.Radiosity[child * channels + c];
              means[1][c] += finer.IncidentRadiation[child * channels + c];
              means[2][c] += finer.AbsorbedPowerDensity[child * channels + c];
            }
          });
        for (int f = 0; f < FaceCount; ++f)
        {
          for (int c = 0; c < channels; ++c)
          {
            level.Faces[(cell * FaceCount + f) * channels + c] =
              static_cast<float>(faces[f * channels + c] / onFace[f]);
          }
        }
        for (int c = 0; c < channels; ++c)
        {
          level.Radiosity[cell * channels + c] = static_cast<float>(means[0][c] / children);
          level.IncidentRadiation[cell * channels + c] = static_cast<float>(means[1][c] / children);
          level.AbsorbedPowerDensity[cell * channels + c] =
            static_cast<float>(means[2][c] / children);
        }
      }
    }
    for (int m = top; m >= 1; --m)
    {
      const Level& level = *this->Levels[m];
      Level& finer = *this->Levels[m - 1];
      for (std::size_t cell = 0; cell < level.State.size(); ++cell)
      {
        if (level.State[cell] == Split)
        {
          continue;
        }
        this->ForEachChild(m, cell,
          [&](std::size_t child, int)
          {
            std::copy_n(level.Faces.begin() + cell * FaceCount * channels, FaceCount * channels,
              finer.Faces.begin() + child * FaceCount * channels);
            for (int c = 0; c < channels; ++c)
            {
              finer.Radiosity[child * channels + c] = level.Radiosity[cell * channels + c];
              finer.IncidentRadiation[child * channels + c] =
                level.IncidentRadiation[cell * channels + c];
              finer.AbsorbedPowerDensity[child * channels + c] =
                level.AbsorbedPowerDensity[cell * channels + c];
            }
          });
      }
    }
  }

  /**
   * The largest minus the smallest face value of the leaves that emit nothing, per channel: the
   * range of the light the scene scatters, as a picture shows it with its lamps saturated. (A lamp
   * is often orders of magnitude brighter than anything it lights; relative to its radiance no
   * lit surface would ever be refined.) All leaves where every leaf emits.
   */
  std::array<double, 3> RadiosityRange() const
  {
    std::array<double, 3> range = this->FaceRange(false);
    if (!(range[0] >= 0.0))
    {
      range = this->FaceRange(true);
    }
    return range;
  }

  /// The largest minus the smallest face value of the leaves (@p emitters: also emitting ones).
  std::array<double, 3> FaceRange(bool emitters) const
  {
    std::array<double, 3> low = { INFINITY, INFINITY, INFINITY };
    std::array<double, 3> high = { -INFINITY, -INFINITY, -INFINITY };
    for (const auto& level : this->Levels)
    {
      const std::vector<float>& emission = level->TheMedium.Emission;
      for (std::size_t cell : level->Leaves)
      {
        const auto own = emission.begin() + cell * this->Channels;
        if (!emitters && std::any_of(own, own + this->Channels, [](float e) { return e > 0.0f; }))
        {
          continue;
        }
        for (int n = 0; n < FaceCount * this->Channels; ++n)
        {
          const double value = level->Faces[cell * FaceCount * this->Channels + n];
          low[n % this->Channels] = std::min(low[n % this->Channels], value);
          high[n % this->Channels] = std::max(high[n % this->Channels], value);
        }
      }
    }
    std::array<double, 3> range = { 0.0, 0.0, 0.0 };
    for (int c = 0; c < this->Channels; ++c)
    {
      range[c] = high[c] - low[c];
    }
    return range;
  }

  /**
   * The dynamic oracle: whether the faces of a leaf differ by more than the threshold, among
   * themselves or from the face of the neighbour each one touches. The paper compares a
   * cluster's own faces, which in thin haze are always equal (its light is isotropic); the jump
   * to the neighbours is what shows there that one element cannot represent the light across it
   * (beside a lamp, at the edge of a shadow).
   */
  bool SpreadsFaces(int m, std::size_t cell, const std::array<double, 3>& range) const
  {
    const Level& level = *this->Levels[m];
    const int channels = this->Channels;
    const std::array<int, 3>& extent = level.TheMedium.GetExtent();
    const std::array<int, 3> ijk = { static_cast<int>(cell % extent[0]),
      static_cast<int>((cell / extent[0]) % extent[1]),
      static_cast<int>(cell / (static_cast<std::size_t>(extent[0]) * extent[1])) };
    const std::size_t stride[3] = { 1, static_cast<std::size_t>(extent[0]),
      static_cast<std::size_t>(extent[0]) * extent[1] };
    const float* own = level.Faces.data() + cell * FaceCount * channels;
    for (int c = 0; c < channels; ++c)
    {
      const double limit = this->Settings.RadiosityThreshold * range[c];
      double low = INFINITY;
      double high = -INFINITY;
      for (int f = 0; f < FaceCount; ++f)
      {
        const double value = own[f * channels + c];
        low = std::min(low, value);
        high = std::max(high, value);
        const int axis = f / 2;
        const bool plus = f % 2 == 1;
        if (plus ? ijk[axis] + 1 < extent[axis] : ijk[axis] > 0)
        {
          const std::size_t neighbour = plus ? cell + stride[axis] : cell - stride[axis];
          const double across = level.Faces[(neighbour * FaceCount + (f ^ 1)) * channels + c];
          if (std::fabs(value - across) > limit)
          {
            return true;
          }
        }
      }
      if (high - low > limit)
      {
        return true;
      }
    }
    return false;
  }

  /// The static oracle: whether a detail inside the cluster exceeds the thresholds.
  bool HasDetail(int m, std::size_t cell) const
  {
    return this->Media.GetOpacityDetail(m, cell) > this->Settings.OpacityThreshold ||
      this->Media.GetEmissionDetail(m, cell) > this->Settings.EmissionThreshold;
  }

  /**
   * Splits the leaves above level @p stage the oracles select: the dynamic oracle on the leaves
   * as they are (one level per call), the static one also on the children this creates. Returns
   * the number of cells split.
   */
  std::size_t Refine(int stage)
  {
    const int top = this->Settings.HierarchyLevels;
    const std::array<double, 3> range = this->RadiosityRange();
    std::vector<std::vector<std::size_t>> dynamic(top + 1);
    for (int m = stage + 1; m <= top; ++m)
    {
      for (std::size_t cell : this->Levels[m]->Leaves)
      {
        if (this->SpreadsFaces(m, cell, range))
        {
          dynamic[m].push_back(cell);
        }
      }
    }
    std::size_t count = 0;
    for (int m = top; m > stage; --m)
    {
      Level& level = *this->Levels[m];
      auto selected = dynamic[m].begin();
      for (std::size_t cell = 0; cell < level.State.size(); ++cell)
      {
        if (level.State[cell] != Leaf)
        {
          continue;
        }
        std::uint8_t by = this->HasDetail(m, cell) ? StaticOracle : 0;
        while (selected != dynamic[m].end() && *selected < cell)
        {
          ++selected;
        }
        if (selected != dynamic[m].end() && *selected == cell)
        {
          by |= DynamicOracle;
        }
        if (by != 0)
        {
          this->SplitLeaf(m, cell, by);
          ++count;
        }
      }
    }
    if (count > 0)
    {
      this->CollectLeaves();
    }
    return count;
  }

  /**
   * Makes the children of leaf @p cell at level @p m leaves that start from it by an over
   * operation: a child's face on the parent's surface keeps the parent's face value (the power
   * leaving the parent is unchanged: no energy is added), a face between siblings is the child's
   * own share (its opacity) of the parent's mean radiance over the parent's value along that face.
   */
  void SplitLeaf(int m, std::size_t cell, std::uint8_t by)
  {
    Level& level = *this->Levels[m];
    Level& finer = *this->Levels[m - 1];
    level.State[cell] = Split;
    level.RefinedBy[cell] = by;
    const int channels = this->Channels;
    const std::array<double, 3>& h = finer.TheMedium.GetSpacing();
    const double edge = std::min({ h[0], h[1], h[2] });
    const float* parent = level.Faces.data() + cell * FaceCount * channels;
    double mean[3] = {};
    for (int f = 0; f < FaceCount; ++f)
    {
      for (int c = 0; c < channels; ++c)
      {
        mean[c] += parent[f * channels + c] / FaceCount;
      }
    }
    this->ForEachChild(m, cell,
      [&](std::size_t child, int offset)
      {
        finer.State[child] = Leaf;
        for (int c = 0; c < channels; ++c)
        {
          const double opacity =
            -std::expm1(-static_cast<double>(finer.TheMedium.Extinction[child * channels + c]) * edge);
          for (int f = 0; f < FaceCount; ++f)
          {
            const double along = parent[f * channels + c];
            finer.Faces[(child * FaceCount + f) * channels + c] =
              static_cast<float>(this->OnParentFace(m, cell, offset, f)
                  ? along
                  : opacity * mean[c] + (1.0 - opacity) * along);
          }
        }
      });
  }

  void CollectLeaves()
  {
    this->LeafCount = 0;
    for (auto& level : this->Levels)
    {
      level->Leaves.clear();
      for (std::size_t cell = 0; cell < level->State.size(); ++cell)
      {
        if (level->State[cell] == Leaf)
        {
          level->Leaves.push_back(cell);
        }
      }
      this->LeafCount += level->Leaves.size();
    }
  }

  void Finish(SolverResult& result, bool converged)
  {
    const Level& voxels = *this->Levels[0];
    const int channels = this->Channels;
    result.Channels = channels;
    result.Device = this->Levels.back()->Operator->GetDeviceDescription();
    result.Faces = voxels.Faces;
    result.Radiosity = voxels.Radiosity;
    result.IncidentRadiation = voxels.IncidentRadiation;
    result.AbsorbedPowerDensity = voxels.AbsorbedPowerDensity;
    result.Steps = std::move(this->Steps);
    result.Iterations = static_cast<int>(result.Steps.size());
    result.Residual = this->Residual;
    result.Converged = converged;
    result.Accelerated = false;
    result.EmittedPower.assign(channels, 0.0);
    result.AbsorbedPower.assign(channels, 0.0);
    result.EscapedPower.assign(channels, 0.0);
    result.Hierarchy.clear();
    for (const auto& level : this->Levels)
    {
      for (std::size_t cell : level->Leaves)
      {
        for (int c = 0; c < channels; ++c)
        {
          result.EmittedPower[c] += level->Emitted[cell * channels + c];
          result.AbsorbedPower[c] += level->Absorbed[cell * channels + c];
          result.EscapedPower[c] += level->Escaped[cell * channels + c];
        }
      }
      HierarchyLevel out;
      out.Extent = level->TheMedium.GetExtent();
      out.Spacing = level->TheMedium.GetSpacing();
      out.IsLeaf.resize(level->State.size());
      std::transform(level->State.begin(), level->State.end(), out.IsLeaf.begin(),
        [](std::uint8_t state) { return static_cast<std::uint8_t>(state == Leaf); });
      out.RefinedBy = level->RefinedBy;
      out.Radiosity = level->Radiosity;
      result.Hierarchy.push_back(std::move(out));
    }
  }

  const SolverSettings& Settings;
  const FlatSolver::ProgressCallback& Progress;
  const SweepOperatorFactory& Factory;
  const MediumHierarchy Media;
  const int Channels;
  std::vector<std::unique_ptr<Level>> Levels;
  std::size_t LeafCount = 0;
  SweepOutputs Outputs; ///< the last level's sweep, reused between levels
  std::vector<RelaxationStep> Steps;
  double Residual = INFINITY;
};
} // namespace

HierarchicalSolver::HierarchicalSolver(const Medium& medium, const SolverSettings& settings)
  : TheMedium(medium)
  , Settings(settings)
{
}

bool HierarchicalSolver::Solve(SolverResult& result, const FlatSolver::ProgressCallback& progress,
  const SweepOperatorFactory& backend) const
{
  const int maximum = HaarPyramid::GetMaximumLevels(this->TheMedium.GetExtent());
  if (this->Settings.HierarchyLevels < 0 || this->Settings.HierarchyLevels > maximum)
  {
    throw std::invalid_argument("HierarchyLevels must be between 0 and " +
      std::to_string(maximum) + " for this grid (" + std::to_string(this->Settings.HierarchyLevels) +
      " was asked for)");
  }
  if (this->Settings.HierarchyLevels == 0)
  {
    return FlatSolver(this->TheMedium, this->Settings).Solve(result, progress, backend);
  }
  bool finished = false;
  SolverResult computed;
  const vtkSMPTools::Config threads(this->Settings.NumberOfThreads, "STDThread", false);
  vtkSMPTools::LocalScope(threads,
    [&]()
    {
      finished =
        Hierarchy(this->TheMedium, this->Settings, progress, backend).Run(computed);
    });
  if (finished)
  {
    result = std::move(computed);
  }
  return finished;
}

std::size_t HierarchicalSolver::EstimateMemory(const Medium& medium, const SolverSettings& settings)
{
  const std::size_t flat = FlatSolver::EstimateMemory(medium, settings);
  if (settings.HierarchyLevels <= 0)
  {
    return flat;
  }
  // Every level at most as large as the voxels' (8/7 of them in all), plus the five Haar
  // pyramids of MediumHierarchy (lowpass and seven details per cell) and their inputs.
  const std::size_t values = medium.GetNumberOfVoxels() * medium.GetNumberOfChannels();
  return flat * 8 / 7 + values * sizeof(float) * (5 * (2 + HaarPyramid::DetailTypes) + 4);
}

} // namespace globalcube
