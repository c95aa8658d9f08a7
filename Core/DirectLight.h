// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DirectLight.h
 * The light that reaches each voxel straight from the emitters, computed by rays aimed at them
 * (docs/method.md §4c): the first-collision source of discrete-ordinates codes, which removes the
 * ray effects a fixed set of directions has around small bright sources.
 *
 * The faces of the global cube are split into the emitters' own light D = Q e and the scattered
 * light X. The relaxation solves X = b + K X, where b, the faces the direct light makes by its
 * first scattering, comes from here: at every receiver the emitters are cut into clusters of a
 * binary tree (a cluster stands for its emitters where it looks small from the receiver, as in
 * Barnes-Hut, or where a bound on its light is a small share of the receiver's, as in
 * Lightcuts; so the clusters per receiver grow with the log of the emitters), each cluster's light
 * travels to the receiver along one ray of exact transmittance (voxel traversal), and enters the
 * receiver's cell model as the radiance of the pixel that looks at it. Translucent emitters send
 * their volume emission, opaque ones the light of their faces that no opaque neighbour covers.
 * Emitters within NearField voxels of a receiver (per axis) subtend many of its pixels: there its
 * own pixels gather them, as the global cube does, each pixel split into sub-rays where an
 * emitter's edge crosses it, so that the near field's light does not depend on where the pixels'
 * rays fall. The direct light is made conservative per emitter: the power all receivers collect
 * from it plus what escapes the grid along its own rays is scaled to the power it emits, so that
 * the direct pass delivers plus lets escape exactly what the emitters emit. Where the first
 * scattering is anisotropic, b leaves as lobes about the direction the direct light arrives along,
 * gathered with the exact phase function (FirstScattering.h).
 */
#ifndef globalcube_DirectLight_h
#define globalcube_DirectLight_h

#include <array>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace globalcube
{
class CellModel;
class CubeTables;
class Distribution;
class Medium;
struct SweepOutputs;
struct SweepTally;

class DirectLight
{
public:
  /// How finely the emitters are clustered.
  struct Options
  {
    /// A cluster stands for its emitters where its size over its distance from the receiver is
    /// below this (radians; Barnes-Hut's opening angle)...
    double OpeningAngle = 0.25;
    /// ... or where a bound on its light is below this share of the receiver's direct light (the
    /// Lightcuts criterion). Both 0: every emitter is aimed at.
    double ClusterError = 0.01;
    /// Emitters within this many voxels of a receiver (per axis) are gathered by its pixels' rays.
    int NearField = 2;
    /// ... a pixel that an emitter's edge crosses split into sub-rays over its solid angle, as
    /// fine as the pixels of a global cube of at least this R: one ray of a wide pixel sees a near
    /// emitter or misses it (ray effects next to the emitters). 0: the pixels' own rays.
    int NearFieldResolution = 32;
    /// Where voxels scatter anisotropically, gather their b as Henyey-Greenstein lobes about
    /// the direction the direct light arrives along (FirstScattering.h), not through their faces.
    bool ExactFirstScattering = true;
  };

  /// Gets the fraction of the direct pass done; returns false to abort it.
  using Progress = std::function<bool(double)>;

  /**
   * The direct light of the emitters of @p emitting (its Source) with the tables and cell model of
   * a sweep on the same grid. Call Compute before anything else.
   */
  DirectLight(const Medium& emitting, const CubeTables& tables, const CellModel& cell);
  DirectLight(const Medium& emitting, const CubeTables& tables, const CellModel& cell,
    const Options& options);
  DirectLight(const DirectLight&) = delete;
  DirectLight& operator=(const DirectLight&) = delete;

  /**
   * Run the direct pass; false when @p progress aborted it. With @p processes, each process
   * computes its share of the receivers (OwnShare) and every process gets the whole result, the
   * same as one process's to the bit; @p progress must then not abort.
   */
  bool Compute(const Progress& progress = Progress(), const Distribution* processes = nullptr);

  /**
   * b per face value ((voxel * 6 + face) * channels + channel): the light the direct light
   * leaves each face with after its first scattering. Where that scattering is anisotropic and
   * gathered as lobes (Options::ExactFirstScattering, FirstScattering.h), the lobes' b is not
   * here: in its place are the faces the receivers make of the lobes' light.
   */
  const std::vector<float>& GetSourceFaces() const { return this->SourceFaces; }
  /**
   * Replace b by @p faces (as GetSourceFaces holds them): a coarse level of the hierarchy takes
   * the voxels' b aggregated as the element tree aggregates faces, so that its leaves carry the
   * light the final gathers start from.
   */
  void SetSourceFaces(std::vector<float> faces) { this->SourceFaces = std::move(faces); }
  /// Per face value, the faces no sweep changes and the relaxation does not carry: the emitters'
  /// own Q e (D), and the b of the lobes.
  const std::vector<float>& GetUnrelaxedFaces() const { return this->UnrelaxedFaces; }

  /**
   * Adds to the outputs of a sweep of the scattered light X on the same grid (whose faces are X
   * alone) what D and b contribute: radiosity, G, absorbed power, the emitted power, and the
   * direct light that escapes the grid. @p escapedSource: the power escaping through the
   * gather with faces b (TransportBalance::EscapedPower), per voxel and channel.
   */
  void AddTo(SweepOutputs& outputs, const std::vector<double>& escapedSource) const;
  /**
   * What the voxel means of G (VoxelMeans.h) need of the light of the rays aimed at emitters and
   * clusters (not the near field's, not the emitters' own), whose form is known: per voxel and
   * channel, its exact mean over the voxel (over 2^3 Gauss-Legendre points) less its G at the
   * centre; per voxel, channel and axis ((voxel * channels + channel) * 3 + axis) its second
   * difference from the neighbours' centres, 0 where a neighbour is outside the grid or opaque.
   */
  const std::vector<float>& GetAimedMeanShift() const { return this->AimedMeanShift; }
  const std::vector<float>& GetAimedSecondDifferences() const
  {
    return this->AimedSecondDifferences;
  }
  /// Adds to @p tally's Incident the direct light's G (times the voxel volume) at @p receivers
  /// (empty: every voxel), which no sweep changes.
  void AddIncident(const std::vector<std::size_t>& receivers, SweepTally& tally) const;

  /// Emitting voxels (a Source and an extinction in some channel).
  std::size_t GetNumberOfEmitters() const { return this->Emitters.size(); }
  /// Rays aimed at clusters per receiver, on average.
  double GetRaysPerReceiver() const { return this->RaysPerReceiver; }
  /// The smallest and largest factor that made an emitter's direct light conservative (1, 1
  /// without emitters): the direct pass's own discretisation error.
  double GetSmallestCorrection() const { return this->SmallestCorrection; }
  double GetLargestCorrection() const { return this->LargestCorrection; }
  /// Values (voxel and channel) whose first scattering is gathered as a lobe, and the smallest
  /// and largest factor that made the lobes' gather conservative (1, 1 without lobes).
  std::size_t GetNumberOfLobes() const { return this->NumberOfLobes; }
  double GetSmallestLobeCorrection() const { return this->SmallestLobeCorrection; }
  double GetLargestLobeCorrection() const { return this->LargestLobeCorrection; }
  /// Seconds the direct pass took.
  double GetSeconds() const { return this->Seconds; }

  /// Bytes the direct light of @p medium takes at its peak (its per-voxel results and, where
  /// the first scattering leaves as lobes, their arrival directions and FirstScattering's
  /// passes).
  static std::size_t EstimateMemory(const Medium& medium);

private:
  /// One emitting voxel; per channel its radiance S = Q e, the power P = S sum_k dOmega_k w_k
  /// that leaves it, and the part of P that escapes the grid along its own rays.
  struct Emitter
  {
    std::size_t Voxel;
    std::array<int, 3> Index;
    std::array<double, 3> Radiance;
    std::array<double, 3> Power;
    std::array<double, 3> Escape;
    /// Per face and channel where the voxel is opaque: S times the face's area where no opaque
    /// voxel covers the face (it then radiates as a Lambertian surface), else 0.
    std::array<std::array<double, 3>, 6> FaceIntensity;
  };
  /// A node of the emitter tree: the emitters [Begin, End) in tree order.
  struct Cluster
  {
    std::size_t Begin;
    std::size_t End;
    std::array<int, 3> Lower; ///< voxel index bounds, inclusive
    std::array<int, 3> Upper;
    /// The translucent emitters' power-weighted centre, world coordinates from the grid's corner.
    std::array<double, 3> Centre;
    /// Per face direction, the intensity-weighted centre of the opaque emitters' uncovered faces.
    std::array<std::array<double, 3>, 6> FaceCentre;
    std::array<double, 3> Power; ///< per channel
    /// Per channel, the intensity of the translucent emitters (their power over 4 pi), and per
    /// face direction that of the opaque emitters' uncovered faces (Emitter::FaceIntensity).
    std::array<double, 3> Isotropic;
    std::array<std::array<double, 3>, 6> FaceIntensity;
    double Extinction; ///< the largest of its translucent emitters, any channel
    std::array<int, 2> Children; ///< -1, -1 for a single emitter
  };
  class ReceiverPass;
  /// A sub-ray of a pixel for the near field: its direction, and its sub-pixel's solid angle over
  /// the pixel's.
  struct NearFieldRay
  {
    std::array<double, 3> Direction;
    double Weight;
  };

  /// The emitters, their tree, and the receivers near them.
  void FindEmitters();
  int BuildNode(std::size_t begin, std::size_t end);
  /// The emitter of @p voxel (index into Emitters), or -1.
  int EmitterAt(std::size_t voxel) const;
  void EscapeOfEmitters();
  /// The near field's sub-rays of every pixel (NearFieldRays).
  void BuildNearFieldRays();
  /// The conservative factors per emitter and node from the power collected per node, part of
  /// its light (DirectLight.cxx) and channel.
  void Conserve(const std::vector<double>& collected);
  /// The conservative factors of part @p part of node @p node's light, per channel.
  const std::array<double, 3>& Scale(int node, int part) const;
  /// The lobes of b gathered (FirstScattering.h), and their results taken in; false when
  /// @p progress aborted.
  bool ScatterLobes(const Progress& progress, const Distribution* processes);

  const Medium& Emitting;
  const CubeTables& Tables;
  const CellModel& Cell;
  const Options Settings;

  std::vector<Emitter> Emitters; ///< in tree order
  std::vector<Cluster> Nodes;    ///< Nodes[0] is the root
  std::vector<int> LeafOf;       ///< per emitter: its leaf node
  /// (voxel, emitter) in voxel order, and per voxel whether an emitter is within NearField.
  std::vector<std::pair<std::size_t, int>> EmitterOfVoxel;
  std::vector<bool> NearEmitter;
  /// NearFieldRaysPerPixel sub-rays per pixel, pixel by pixel, and the directions of each
  /// pixel's four corners.
  std::vector<NearFieldRay> NearFieldRays;
  std::vector<std::array<double, 3>> NearFieldCorners;
  int NearFieldRaysPerPixel = 1;
  /// Per node (and leaf emitter), part of its light and channel: the factor that makes its direct
  /// light conservative (Scale).
  std::vector<std::array<double, 3>> NodeScale;

  std::vector<float> SourceFaces;
  std::vector<float> UnrelaxedFaces;
  std::vector<float> Radiosity;
  std::vector<float> IncidentRadiation;
  std::vector<float> AimedMeanShift;
  std::vector<float> AimedSecondDifferences;
  /// Per value and axis: the mean direction of travel of the direct light collided there,
  /// weighted by its collided power (its length the mean cosine); 0 where the value has no lobe.
  /// Only while the lobes are computed: empty without them and once ScatterLobes used it.
  std::vector<float> ArrivalDirection;
  std::vector<double> AbsorbedPower;
  std::vector<double> EmittedPower;
  std::vector<double> EscapedPower;
  double RaysPerReceiver = 0.0;
  double SmallestCorrection = 1.0;
  double LargestCorrection = 1.0;
  std::size_t NumberOfLobes = 0;
  double SmallestLobeCorrection = 1.0;
  double LargestLobeCorrection = 1.0;
  double Seconds = 0.0;
};

} // namespace globalcube

#endif
