// SPDX-License-Identifier: BSD-3-Clause
#include "HierarchicalSolver.h"

#include "Discretisation.h"
#include "Effects.h"
#include "HaarPyramid.h"
#include "MediumHierarchy.h"
#include "Relaxation.h"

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

/// The update to which the light is relaxed between refinements: enough for the dynamic oracle,
/// whose thresholds are far coarser, and a fraction of the sweeps to the tolerance.
constexpr double RefinementTolerance = 1e-2;

/// Faces darker than this fraction of the brightest converge in absolute terms (LargestUpdate).
constexpr float DarkFaces = 1e-3f;

enum Oracle : std::uint8_t
{
  StaticOracle = 1,
  DynamicOracle = 2
};

/**
 * The largest relative change from @p before to @p after of @p count values, relative to the new
 * value but to no less than @p floor: a refinement leaves light inside opaque or shadowed children
 * that then decays towards 0 geometrically, with a relative change that never gets small.
 */
double LargestUpdate(const float* before, const float* after, std::size_t count, float floor)
{
  double largest = 0.0;
  for (std::size_t n = 0; n < count; ++n)
  {
    const float scale = std::max(after[n], floor);
    if (scale > 0.0f)
    {
      largest = std::max(largest, static_cast<double>(std::fabs(after[n] - before[n]) / scale));
    }
  }
  return largest;
}

/// The (i, j, k) of cell @p cell on a grid of @p extent cells.
std::array<int, 3> CellCoordinates(const std::array<int, 3>& extent, std::size_t cell)
{
  return { static_cast<int>(cell % extent[0]), static_cast<int>((cell / extent[0]) % extent[1]),
    static_cast<int>(cell / (static_cast<std::size_t>(extent[0]) * extent[1])) };
}

/// One level of the octree: its grid, the discretisation there and the state of its cells.
struct Level : Discretisation
{
  Level(const Medium& medium, int resolution)
    : Discretisation(medium, resolution)
  {
    EmissionFaces(medium, this->Cell, this->Emission);
    const std::size_t cells = medium.GetNumberOfVoxels();
    const std::size_t values = cells * medium.GetNumberOfChannels();
    this->State.assign(cells, Covered);
    this->RefinedBy.assign(cells, 0);
    this->Faces.assign(values * FaceCount, 0.0f);
    this->Radiosity.assign(values, 0.0f);
    this->IncidentRadiation.assign(values, 0.0f);
    this->AbsorbedPowerDensity.assign(values, 0.0f);
  }

  std::vector<std::uint8_t> State;
  std::vector<std::uint8_t> RefinedBy;
  std::vector<std::size_t> Leaves; ///< ascending
  std::size_t FirstLeaf = 0;       ///< index of Leaves[0] among all leaves (levels 0..M)
  std::vector<float> Emission;     ///< Q e of every cell, as Faces
  SweepOutputs Outputs;            ///< the level's last sweep
  /// The face values the level's receivers gather: the leaves' own, averaged over split cells
  /// and repeated in covered ones. [(cell * FaceCount + face) * channels + channel].
  std::vector<float> Faces;
  /// Per cell and channel, kept like Faces.
  std::vector<float> Radiosity;
  std::vector<float> IncidentRadiation;
  std::vector<float> AbsorbedPowerDensity;
};

/// The per-cell outputs of a level, beside where a sweep leaves each of them.
const std::pair<std::vector<float> Level::*, std::vector<float> SweepOutputs::*> CellOutputs[] = {
  { &Level::Radiosity, &SweepOutputs::Radiosity },
  { &Level::IncidentRadiation, &SweepOutputs::IncidentRadiation },
  { &Level::AbsorbedPowerDensity, &SweepOutputs::AbsorbedPowerDensity }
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
    top.Faces = top.Emission;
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
      int steps = 0;
      this->StageProgress = 0.0;
      // Refine, relax far enough for the dynamic oracle, and again until it asks for nothing
      // more; then relax to the tolerance. The top level is never refined.
      if (stage<top&& this->Refine(stage)> 0)
      {
        do
        {
          if (!this->RelaxLeaves(stage, RefinementTolerance, steps))
          {
            return false;
          }
        } while (this->Refine(stage) > 0);
      }
      if (!this->RelaxLeaves(stage, this->Settings.ConvergenceTolerance, steps))
      {
        return false;
      }
      converged = converged && this->Residual < this->Settings.ConvergenceTolerance;
    }
    SweepOutputs gathered;
    if (!this->FinalGather(gathered))
    {
      return false;
    }
    this->Finish(result, gathered, converged);
    result.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return true;
  }

  /// Per-face values of every leaf, [(leaf * FaceCount + face) * channels + channel] in leaf order
  /// (by level, then by cell), from the per-cell vector @p of returns for each level.
  template <typename Values>
  std::vector<float> Pack(Values&& of) const
  {
    const std::size_t width = FaceCount * this->Channels;
    std::vector<float> packed(this->LeafCount * width);
    for (const auto& level : this->Levels)
    {
      const std::vector<float>& values = of(*level);
      for (std::size_t n = 0; n < level->Leaves.size(); ++n)
      {
        std::copy_n(values.begin() + level->Leaves[n] * width, width,
          packed.begin() + (level->FirstLeaf + n) * width);
      }
    }
    return packed;
  }

  /// The leaves' faces from @p packed (Pack's layout), then every level synchronised.
  void UnpackFaces(const std::vector<float>& packed)
  {
    const std::size_t width = FaceCount * this->Channels;
    for (auto& level : this->Levels)
    {
      for (std::size_t n = 0; n < level->Leaves.size(); ++n)
      {
        std::copy_n(packed.begin() + (level->FirstLeaf + n) * width, width,
          level->Faces.begin() + level->Leaves[n] * width);
      }
    }
    this->Synchronise();
  }

  /// The brightest face value of the leaves' last sweep.
  float BrightestSweptFace() const
  {
    float brightest = 0.0f;
    for (const auto& level : this->Levels)
    {
      const std::size_t width = FaceCount * this->Channels;
      for (std::size_t cell : level->Leaves)
      {
        const auto own = level->Outputs.Faces.begin() + cell * width;
        brightest = std::max(brightest, *std::max_element(own, own + width));
      }
    }
    return brightest;
  }

  /**
   * The largest relative change of a leaf's faces in its level's last sweep, over the faces loaded
   * before it (faces darker than DarkFaces times the brightest count as that bright); with
   * @p take the new faces replace them.
   */
  double TakeFaces(bool take)
  {
    const std::size_t width = FaceCount * this->Channels;
    const float floor = DarkFaces * this->BrightestSweptFace();
    double maxUpdate = 0.0;
    for (auto& level : this->Levels)
    {
      for (std::size_t cell : level->Leaves)
      {
        const float* swept = level->Outputs.Faces.data() + cell * width;
        float* faces = level->Faces.data() + cell * width;
        maxUpdate = std::max(maxUpdate, LargestUpdate(faces, swept, width, floor));
        if (take)
        {
          std::copy_n(swept, width, faces);
        }
      }
    }
    return maxUpdate;
  }

  /// The leaves' radiosity, G and absorbed power from their last sweep.
  void TakeOutputs()
  {
    for (auto& level : this->Levels)
    {
      for (const auto& output : CellOutputs)
      {
        const std::vector<float>& swept = level->Outputs.*output.second;
        std::vector<float>& values = (*level).*output.first;
        for (std::size_t cell : level->Leaves)
        {
          std::copy_n(swept.begin() + cell * this->Channels, this->Channels,
            values.begin() + cell * this->Channels);
        }
      }
    }
  }

  /// Gathers every leaf of every level from the synchronised faces (LeafSweep::Sweep).
  bool SweepLeaves(const std::function<bool(double)>& progress, SweepTally& tally)
  {
    tally = SweepTally();
    std::size_t swept = 0;
    for (auto& level : this->Levels)
    {
      if (level->Leaves.empty())
      {
        continue;
      }
      SweepOperator& sweep = level->GetOperator(this->Factory);
      const double before = static_cast<double>(swept) / this->LeafCount;
      const double share = static_cast<double>(level->Leaves.size()) / this->LeafCount;
      SweepTally levelTally;
      sweep.SetReceivers(level->Leaves);
      sweep.LoadFaces(level->Faces);
      if (!sweep.Sweep([&](double fraction)
            { return !progress || progress(before + share * fraction); },
            levelTally))
      {
        return false;
      }
      sweep.StoreOutputs(level->Outputs);
      tally.VoxelSteps += levelTally.VoxelSteps;
      swept += level->Leaves.size();
    }
    tally.MaxUpdate = this->TakeFaces(false);
    return true;
  }

  /// The device of the top level's sweeps (every level runs on the same backend).
  std::string GetDeviceDescription()
  {
    return this->Levels.back()->GetOperator(this->Factory).GetDeviceDescription();
  }

  /// The leaves' faces become their last sweep's, and every level is synchronised.
  void ChainLeafFaces()
  {
    this->TakeFaces(true);
    this->Synchronise();
  }

private:
  /// Relaxes the current leaves (Relaxation over a LeafSweep) until the update is below
  /// @p tolerance (or the tolerance); false when aborted.
  bool RelaxLeaves(int stage, double tolerance, int& steps);
  double StageProgress = 0.0; ///< of the current stage, for the progress bar

  /**
   * Visits every child of @p cell at level @p m >= 1: visit(child index, on-parent faces), bit f
   * of the latter set where the child lies on the side of its parent that face f looks out of (a
   * parent with one child along an axis has it on both sides).
   */
  template <typename Visit>
  void ForEachChild(int m, std::size_t cell, Visit&& visit) const
  {
    const std::array<int, 3> ijk = CellCoordinates(this->Levels[m]->TheMedium.GetExtent(), cell);
    const std::array<int, 3>& fine = this->Levels[m - 1]->TheMedium.GetExtent();
    for (int offset = 0; offset < 8; ++offset)
    {
      std::array<int, 3> child;
      unsigned onParent = 0;
      for (int a = 0; a < 3; ++a)
      {
        const int high = (offset >> a) & 1;
        child[a] = 2 * ijk[a] + high;
        const bool alone = 2 * ijk[a] + 1 >= fine[a];
        onParent |= (high || alone ? 2u : 0u) << (2 * a); // the + face
        onParent |= (!high ? 1u : 0u) << (2 * a);         // the - face
      }
      if (child[0] < fine[0] && child[1] < fine[1] && child[2] < fine[2])
      {
        visit(
          (static_cast<std::size_t>(child[2]) * fine[1] + child[1]) * fine[0] + child[0], onParent);
      }
    }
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
        double means[3][3] = {}; // CellOutputs per channel
        int children = 0;
        this->ForEachChild(m, cell,
          [&](std::size_t child, unsigned onParent)
          {
            ++children;
            for (int f = 0; f < FaceCount; ++f)
            {
              if (!(onParent & (1u << f)))
              {
                continue;
              }
              ++onFace[f];
              for (int c = 0; c < channels; ++c)
              {
                faces[f * channels + c] += finer.Faces[(child * FaceCount + f) * channels + c];
              }
            }
            for (int o = 0; o < 3; ++o)
            {
              for (int c = 0; c < channels; ++c)
              {
                means[o][c] += (finer.*CellOutputs[o].first)[child * channels + c];
              }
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
        for (int o = 0; o < 3; ++o)
        {
          for (int c = 0; c < channels; ++c)
          {
            (level.*CellOutputs[o].first)[cell * channels + c] =
              static_cast<float>(means[o][c] / children);
          }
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
          [&](std::size_t child, unsigned)
          {
            std::copy_n(level.Faces.begin() + cell * FaceCount * channels, FaceCount * channels,
              finer.Faces.begin() + child * FaceCount * channels);
            for (const auto& output : CellOutputs)
            {
              std::copy_n((level.*output.first).begin() + cell * channels, channels,
                (finer.*output.first).begin() + child * channels);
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
    const std::array<int, 3> ijk = CellCoordinates(extent, cell);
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

  /// Makes the children of leaf @p cell at level @p m leaves, starting from it (ChildFaces).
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
    this->ForEachChild(m, cell,
      [&](std::size_t child, unsigned onParent)
      {
        finer.State[child] = Leaf;
        float opacity[3];
        for (int c = 0; c < channels; ++c)
        {
          opacity[c] = static_cast<float>(-std::expm1(
            -static_cast<double>(finer.TheMedium.Extinction[child * channels + c]) * edge));
        }
        ChildFaces(parent, finer.Emission.data() + child * FaceCount * channels, opacity, onParent,
          channels, finer.Faces.data() + child * FaceCount * channels);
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
      level->FirstLeaf = this->LeafCount;
      this->LeafCount += level->Leaves.size();
    }
  }

  /**
   * The final gather: every voxel gathers once from the converged hierarchy (the faces of coarse
   * leaves repeated in their voxels), so that the voxels inside coarse leaves see the scene at
   * full resolution -- radiosity's final gather. Its update, the convergence table's last row,
   * is how far the hierarchical answer is from the flat one's fixed point.
   */
  bool FinalGather(SweepOutputs& outputs)
  {
    Level& voxels = *this->Levels[0];
    SweepOperator& sweep = voxels.GetOperator(this->Factory);
    const int top = this->Settings.HierarchyLevels;
    const int gathers = std::max(1, this->Settings.FinalGathers);
    const std::size_t count = voxels.State.size();
    sweep.SetReceivers({});
    for (int gather = 0; gather < gathers; ++gather)
    {
      const Clock::time_point start = Clock::now();
      SweepTally tally;
      sweep.LoadFaces(voxels.Faces);
      const double share = 0.09 / gathers;
      if (!sweep.Sweep(
            [&](double fraction)
            {
              return !this->Progress ||
                this->Progress((top + 0.9 + share * (gather + fraction)) / (top + 1));
            },
            tally))
      {
        return false;
      }
      sweep.StoreOutputs(outputs);
      RelaxationStep row;
      row.Level = 0;
      row.Step = this->Steps.empty() ? 1 : this->Steps.back().Step + 1;
      row.Elements = count;
      row.Rays = count * static_cast<std::size_t>(voxels.Tables.GetNumberOfPixels());
      row.VoxelSteps = tally.VoxelSteps;
      const float brightest = *std::max_element(outputs.Faces.begin(), outputs.Faces.end());
      row.MaxUpdate = LargestUpdate(
        voxels.Faces.data(), outputs.Faces.data(), outputs.Faces.size(), DarkFaces * brightest);
      row.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
      this->Steps.push_back(row);
      voxels.Faces = outputs.Faces;
    }
    return true;
  }

  void Finish(SolverResult& result, SweepOutputs& gathered, bool converged)
  {
    result.TakeOutputs(std::move(gathered), this->Channels);
    result.Device = this->GetDeviceDescription();
    result.Steps = std::move(this->Steps);
    result.Iterations = static_cast<int>(result.Steps.size());
    result.Residual = this->Residual;
    result.Converged = converged;
    result.Accelerated = this->UsedGmres;
    result.SmallestTransportCorrection = this->Levels[0]->GetBalance().SmallestCorrection;
    result.LargestTransportCorrection = this->Levels[0]->GetBalance().LargestCorrection;
    result.Hierarchy.clear();
    for (const auto& level : this->Levels)
    {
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
  std::vector<RelaxationStep> Steps;
  bool UsedGmres = false; ///< some relaxation ran GMRES
  double Residual = INFINITY;
};

/**
 * The sweep of every leaf of a hierarchy, over the leaves' faces packed in leaf order
 * (Hierarchy::Pack): the operator the relaxation (Jacobi or GMRES) drives between refinements.
 */
class LeafSweep : public SweepOperator
{
public:
  explicit LeafSweep(Hierarchy& tree)
    : Tree(tree)
  {
  }

  void LoadFaces(const std::vector<float>& faces) override { this->Tree.UnpackFaces(faces); }
  /// The receivers are the hierarchy's leaves.
  void SetReceivers(const std::vector<std::size_t>&) override {}
  bool Sweep(const std::function<bool(double)>& progress, SweepTally& tally) override
  {
    return this->Tree.SweepLeaves(progress, tally);
  }
  void ChainFaces() override { this->Tree.ChainLeafFaces(); }
  void StoreFaces(std::vector<float>& faces) override
  {
    faces = this->Tree.Pack(
      [](const Level& level) -> const std::vector<float>& { return level.Outputs.Faces; });
  }
  /// The new faces of the leaves, packed; their other outputs go into the hierarchy's levels.
  void StoreOutputs(SweepOutputs& outputs) override
  {
    this->StoreFaces(outputs.Faces);
    this->Tree.TakeOutputs();
  }
  std::string GetDeviceDescription() const override { return this->Tree.GetDeviceDescription(); }

private:
  Hierarchy& Tree;
};

bool Hierarchy::RelaxLeaves(int stage, double tolerance, int& steps)
{
  SolverSettings settings = this->Settings;
  settings.ConvergenceTolerance = std::max(tolerance, settings.ConvergenceTolerance);
  RelaxationStep row;
  row.Level = stage;
  row.Elements = this->LeafCount;
  for (const auto& level : this->Levels)
  {
    row.Rays += level->Leaves.size() * static_cast<std::size_t>(level->Tables.GetNumberOfPixels());
  }
  // Progress: each stage an equal share, a relaxation within it a share that shrinks as the
  // stage goes on (how many refinements follow is not known).
  const int top = this->Settings.HierarchyLevels;
  const double stageDone = top - stage;
  const double done = this->StageProgress;
  const double share = 0.5 * (1.0 - done);
  const FlatSolver::ProgressCallback progress = [&](double fraction)
  {
    return !this->Progress ||
      this->Progress(std::min(0.99, (stageDone + done + share * fraction) / (top + 1)));
  };
  const auto leafFaces = [](const Level& level) -> const std::vector<float>&
  { return level.Faces; };
  const auto leafEmission = [](const Level& level) -> const std::vector<float>&
  { return level.Emission; };
  LeafSweep sweep(*this);
  Relaxation relaxation(sweep, this->Pack(leafEmission), settings, progress, row, steps);
  // The leaves of several levels are no grid to diffuse on: GMRES runs without preconditioner.
  if (!relaxation.Run(this->Pack(leafFaces), Relaxation::Choose(settings)))
  {
    return false;
  }
  this->UsedGmres = this->UsedGmres || relaxation.UsedGmres();
  SweepOutputs outputs;
  sweep.StoreOutputs(outputs);
  this->ChainLeafFaces();
  std::vector<RelaxationStep>& relaxed = relaxation.GetSteps();
  steps += static_cast<int>(relaxed.size());
  this->Steps.insert(this->Steps.end(), relaxed.begin(), relaxed.end());
  this->Residual = relaxation.GetResidual();
  this->StageProgress = done + share;
  return true;
}
} // namespace

void ChildFaces(const float* parent, const float* emission, const float* opacity,
  unsigned onParentFaces, int channels, float* child)
{
  for (int f = 0; f < FaceCount; ++f)
  {
    for (int c = 0; c < channels; ++c)
    {
      const int n = f * channels + c;
      child[n] = (onParentFaces & (1u << f))
        ? parent[n]
        : opacity[c] * emission[n] + (1.0f - opacity[c]) * parent[n];
    }
  }
}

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
    throw std::invalid_argument("HierarchyLevels must be between 0 and " + std::to_string(maximum) +
      " for this grid (" + std::to_string(this->Settings.HierarchyLevels) + " was asked for)");
  }
  if (this->Settings.HierarchyLevels == 0)
  {
    return FlatSolver(this->TheMedium, this->Settings).Solve(result, progress, backend);
  }
  const auto solve = [&](const Medium& medium, SolverResult& computed)
  {
    bool finished = false;
    const vtkSMPTools::Config threads(this->Settings.NumberOfThreads, "STDThread", false);
    vtkSMPTools::LocalScope(threads,
      [&]() { finished = Hierarchy(medium, this->Settings, progress, backend).Run(computed); });
    return finished;
  };
  return SolveWithEffects(this->TheMedium, this->Settings, result, solve);
}

std::size_t HierarchicalSolver::EstimateMemory(const Medium& medium, const SolverSettings& settings)
{
  if (settings.HierarchyLevels <= 0)
  {
    return FlatSolver::EstimateMemory(medium, settings);
  }
  // The largest frame buffer of any level (a level's may be set above the voxels').
  SolverSettings largest = settings;
  for (int m = 0; m <= settings.HierarchyLevels; ++m)
  {
    largest.FrameBufferSize =
      std::max(largest.FrameBufferSize, settings.GetLevelFrameBufferSize(m));
  }
  const std::size_t flat = FlatSolver::EstimateMemory(medium, largest);
  // Every level at most as large as the voxels' (8/7 of them in all), plus the five Haar
  // pyramids of MediumHierarchy (lowpass and seven details per cell) and their inputs.
  const std::size_t values = medium.GetNumberOfVoxels() * medium.GetNumberOfChannels();
  return flat * 8 / 7 + values * sizeof(float) * (5 * (2 + HaarPyramid::DetailTypes) + 4);
}

} // namespace globalcube
