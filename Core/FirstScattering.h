// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FirstScattering.h
 * The direct light's first scattering gathered with its exact phase function (docs/method.md
 * §4e).
 *
 * Six face values per voxel cannot hold a forward-peaked phase function: a receiver sees a voxel
 * through the faces that look back at it, blended by projected area, and that blend flattens any
 * lobe (its mean cosine stays far below a Henyey-Greenstein g of 0.6). The light the direct
 * light leaves after its first scattering, b (DirectLight.h), is the part whose direction is
 * known: where a voxel scatters anisotropically, its b leaves as a Henyey-Greenstein lobe about
 * the mean direction the direct light travels in there, of asymmetry g times that direction's
 * mean cosine (so that the lobe's first moment is the single-scattered light's), and every
 * receiver gathers the lobes along its pixels' rays by their value in the ray's direction.
 *
 * The gather of the lobes is conservative by construction, as the transport balance makes the
 * faces' (TransportBalance.h): a first pass counts, per lobe and channel, the cross-section C
 * with which all receivers collect it and the cross-section E with which it escapes the grid
 * along its own rays; the second gathers each lobe scaled to P / (C + E), P the power its b
 * sends, so that what the receivers collect of it plus what escapes is what it sends.
 *
 * What the receivers' cell models make of the lobes' light -- their second scattering -- takes
 * the place of the lobes' b in the relaxation's source. A receiver takes the lobes' light on its
 * centre ray for every face (no face slots): this light has already been scattered once, and is
 * smooth.
 */
#ifndef globalcube_FirstScattering_h
#define globalcube_FirstScattering_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace globalcube
{
class CellModel;
class CubeTables;
class Distribution;
class Medium;

class FirstScattering
{
public:
  /// Gets the fraction of the two passes done; returns false to abort them.
  using Progress = std::function<bool(double)>;

  /// Whether value @p n (voxel * channels + channel) of @p medium scatters its b as a lobe: it
  /// is translucent, it scatters, and its Anisotropy is not 0.
  static bool HasLobe(const Medium& medium, std::size_t n);
  /// Whether any value of @p medium does.
  static bool AnyLobe(const Medium& medium);
  /// Bytes Compute takes for @p medium at its peak: its per-value results and the counting
  /// pass's sums (a divided run's reduction copy among them).
  static std::size_t EstimateMemory(const Medium& medium);

  FirstScattering(const Medium& medium, const CubeTables& tables, const CellModel& cell);
  FirstScattering(const FirstScattering&) = delete;
  FirstScattering& operator=(const FirstScattering&) = delete;

  /**
   * Gather the lobes of @p source (b per face value, (voxel * 6 + face) * channels + channel)
   * about @p arrival (per value and axis, (voxel * channels + channel) * 3 + axis: the mean
   * direction of travel of the direct light collided there, weighted by its collided power; its
   * length is the mean cosine). False when @p progress aborted. With @p processes, each process
   * gathers its share of the receivers (OwnShare) and every process gets the whole result, the
   * same as one process's to the bit; @p progress must then not abort.
   */
  bool Compute(const std::vector<float>& source, const std::vector<float>& arrival,
    const Progress& progress = Progress(), const Distribution* processes = nullptr);

  /// Per value, 1 where its b leaves as a lobe (a lobe that sends light).
  const std::vector<std::uint8_t>& GetLobes() const { return this->Lobes; }
  std::size_t GetNumberOfLobes() const { return this->NumberOfLobes; }
  /// Per face value: the faces the receivers' cell models make of the lobes' light.
  const std::vector<float>& GetScatteredFaces() const { return this->ScatteredFaces; }
  /// Per value, of the lobes' light at each receiver: G at its centre (with its scattered faces'
  /// own share), the mean of its scattered faces, and the power it absorbs (collided less what
  /// its scattered faces send).
  const std::vector<float>& GetIncidentRadiation() const { return this->IncidentRadiation; }
  const std::vector<float>& GetRadiosity() const { return this->Radiosity; }
  const std::vector<double>& GetAbsorbedPower() const { return this->AbsorbedPower; }
  /// Per value, the power of its lobe that escapes the grid.
  const std::vector<double>& GetEscapedPower() const { return this->EscapedPower; }
  /// The smallest and largest factor that made a lobe's gather conservative (1, 1 without
  /// lobes): the lobes' discretisation error.
  double GetSmallestCorrection() const { return this->SmallestCorrection; }
  double GetLargestCorrection() const { return this->LargestCorrection; }

private:
  template <int Channels>
  class Pass;
  template <int Channels>
  bool Run(
    const std::vector<float>& source, const Progress& progress, const Distribution* processes);

  const Medium& TheMedium;
  const CubeTables& Tables;
  const CellModel& Cell;

  std::vector<std::uint8_t> Lobes;
  std::size_t NumberOfLobes = 0;
  /// Per value: the lobe's axis (3) and asymmetry, and its radiance per unit of its shape.
  std::vector<float> Shape;
  std::vector<double> Strength;
  std::vector<float> ScatteredFaces;
  std::vector<float> IncidentRadiation;
  std::vector<float> Radiosity;
  std::vector<double> AbsorbedPower;
  std::vector<double> EscapedPower;
  double SmallestCorrection = 1.0;
  double LargestCorrection = 1.0;
};

} // namespace globalcube

#endif
