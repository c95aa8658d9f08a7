// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CellModel.h
 * What one voxel does with the light the global cube gathered for it: the per-face model
 * (the paper's Chi[p][side] with its scattering and energy-exchange terms, eqs. 31-32, replaced by
 * the consistent model derived in docs/method.md).
 *
 * A voxel keeps six outgoing radiances S_f, one per face. Given the radiance L_k arriving along
 * each pixel k of its global cube, the model returns
 *
 *     S_f = Q e + R ( P_u cbar + (1 - P_u) c_f )
 *
 * where cbar is the collision-weighted mean of the incident radiance (for anisotropic scattering,
 * per face: weighted by the Henyey-Greenstein share of each pixel's light leaving that face), c_f
 * the same mean over the light that enters through face f (each pixel's light split over the faces
 * facing it by projected area, Fig. 6; a face's share of the light is what reaches it past its own
 * neighbour), P_u the escape probability of light born uniformly in the voxel, and Q, R the
 * emission gain and reflectance of a voxel of that thickness and albedo. The limits: an optically
 * thin voxel gives S_f = e + a G / 4 pi on every face; an opaque voxel's face f depends only on e
 * and on the light entering through f; power is conserved exactly (what enters or is born either
 * leaves or is absorbed, never created), and a uniform field S = e / (1 - a) is reproduced.
 */
#ifndef globalcube_CellModel_h
#define globalcube_CellModel_h

#include "CubeTables.h"
#include "PhaseTables.h"

#include <array>
#include <vector>

namespace globalcube
{

/// The optical properties of one voxel in one channel.
struct CellMaterial
{
  double Extinction; ///< sigma_t, may be +infinity
  double Albedo;
  double Emission;         ///< e, a radiance
  double Anisotropy = 0.0; ///< Henyey-Greenstein g
};

/// The result of one update of one voxel in one channel; powers in radiance x area x solid angle.
struct CellUpdate
{
  std::array<double, FaceCount> Faces; ///< new outgoing radiance per face
  double MeanRadiance;      ///< the faces averaged over the voxel's emitting area ("Radiosity")
  double IncidentRadiation; ///< G at the voxel's centre (where the global cube is)
  double EmittedPower;      ///< born in the voxel (opaque voxels: net surface emission Q e E)
  double CollidedPower;     ///< incident power that collides in the voxel
  double LeavingPower;      ///< power that leaves the voxel through its faces
  double AbsorbedPower;     ///< EmittedPower + CollidedPower - LeavingPower
};

/// The full model where the effects analysis would take a shortcut (Effects.h).
struct CellModelOptions
{
  /// Scatter through the phase tables also where g = 0 (the isotropic result, slower).
  bool PhaseEverywhere = false;
  /// Shade the six faces of every voxel, not only of the optically thick ones (CPU backend).
  bool ShadeAllFaces = false;
};

class CellModel
{
public:
  /// @p phase holds the tables of every asymmetry the voxels use (may be null: all isotropic).
  explicit CellModel(const CubeTables& tables, const PhaseTables* phase = nullptr,
    const CellModelOptions& options = CellModelOptions());

  const CellModelOptions& GetOptions() const { return this->Options; }

  /**
   * Update one voxel from what its global cube gathered (all pointers may be null: no light).
   * Values of pixel k are at index k * Stride, values of its receiving-face slot a at
   * (3 k + a) * Stride.
   */
  struct Gather
  {
    const float* Radiance = nullptr;     ///< L_k along the pixel's ray from the centre
    const float* FaceRadiance = nullptr; ///< light entering through each receiving face
    int Stride = 1;
  };
  void Update(const CellMaterial& material, const Gather& gather, CellUpdate& result) const;

  /// P_u: probability that light born uniformly in the voxel leaves it without a collision.
  double UniformEscapeProbability(double extinction) const;

  /**
   * The weights of Update's power sums for a voxel of extinction @p sigma: the collided power is
   * sum_k PerPixel[k] sum_a FaceShare_a L_k,a, the leaving power sum_f PerFace[f] S_f. (What the
   * transport balance needs to walk the gather backwards, TransportBalance.h.) The references stay
   * valid until the next call with another extinction on this thread.
   */
  struct PowerWeights
  {
    const std::vector<double>& PerPixel;
    const std::array<double, FaceCount>& PerFace;
    double UniformEscape;
  };
  PowerWeights GetPowerWeights(double sigma) const;

  /**
   * The collision cross-section A_perp (1 - <exp(-sigma s)>) of a voxel of extinction @p sigma
   * for a beam along @p pixel (A_perp where opaque): per unit radiance, the power a beam
   * collides in the voxel, and by reciprocity the intensity a voxel of unit radiance sends along it.
   */
  static double CollisionCrossSection(double sigma, const CubePixel& pixel);

private:
  struct SigmaFunctions;
  /// The per-pixel and per-face functions of @p sigma, cached per thread for the last value.
  const SigmaFunctions& FunctionsOf(double sigma) const;

  const CubeTables& Tables;
  const PhaseTables* Phase;
  const CellModelOptions Options;
};

class Medium;

/// The value of every face before any light is gathered: each voxel's own emission, Q e
/// (faces[(voxel * FaceCount + face) * channels + channel]).
void EmissionFaces(const Medium& medium, const CellModel& cell, std::vector<float>& faces);

} // namespace globalcube

#endif
