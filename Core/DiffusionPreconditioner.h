// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DiffusionPreconditioner.h
 * Diffusion synthetic acceleration (DSA) of the global cube's relaxation, used as the
 * preconditioner of flexible GMRES (Relaxation.h).
 *
 * At high albedo in optically thick media the error of a sweep S' = Q e + K S that shrinks slowest
 * is smooth and isotropic: on it K acts like "scatter a fraction R_x, diffuse the rest", and the
 * error left after the sweep, (I - K)^-1 K (S' - S), solves a diffusion problem for the isotropic
 * part of the update. Per channel and voxel x (spacing h_d along axis d):
 *
 *     sigma_x (1 - R_x) / R_x  delta_x  +  sum_y c_xy (delta_x - delta_y)  =  sigma_x rbar_x
 *
 * with R_x = 1 - Q_x (1 - a_x) the voxel's response to a uniform unit field (its cell model
 * reproduces S = e / (1 - a): Q_x is its emission gain), rbar_x the mean of the voxel's six face
 * values of the vector preconditioned, and c_xy = 1 / (1.5 h_d^2 (sigma_tr,x + sigma_tr,y)) the
 * conductance between neighbouring voxel centres (diffusion coefficient 1 / (3 sigma_tr),
 * sigma_tr = sigma_t (1 - a g)). Voxels that cannot hold a diffusive field (empty, opaque, not
 * scattering) and the grid's outside are vacuum to the voxels beside them: Marshak's condition,
 * conductance 1 / (h_d (1.5 h_d sigma_tr,x + 2)). The system is symmetric positive definite and
 * solved by conjugate gradients to a loose tolerance; delta is added to all six faces.
 *
 * The diffusion model is not the discrete operator's own limit (no consistent DSA exists for
 * these face unknowns): as a stationary iteration it could diverge where voxels are of optical
 * size about 1, as a Krylov preconditioner it cannot, and it removes the modes GMRES alone
 * resolves slowly.
 */
#ifndef globalcube_DiffusionPreconditioner_h
#define globalcube_DiffusionPreconditioner_h

#include <array>
#include <cstddef>
#include <vector>

namespace globalcube
{
class CellModel;
class Medium;

class DiffusionPreconditioner
{
public:
  DiffusionPreconditioner(const Medium& medium, const CellModel& cell);

  /// Face vectors hold the faces of @p voxels only, in that order (a receiver subset); by
  /// default every voxel's. The other voxels must not be diffusive (their delta is dropped).
  void SetPacking(const std::vector<std::size_t>& voxels) { this->Packing = voxels; }

  /// @p z = @p v + the diffusion correction of @p v's isotropic part (face vectors of the medium).
  void Apply(const std::vector<double>& v, std::vector<double>& z) const;

  /// Voxels (summed over channels) that hold a diffusive field; 0: Apply is the identity.
  std::size_t GetNumberOfDiffusiveVoxels() const { return this->DiffusiveVoxels; }

private:
  /// The diffusion system of one channel on the whole grid (non-diffusive voxels: delta = 0).
  struct System
  {
    std::vector<double> Diagonal;
    std::array<std::vector<double>, 3> Conductance; ///< to the +x, +y, +z neighbour
    std::vector<double> SourceWeight;               ///< sigma_x, 0 where not diffusive
  };
  void Multiply(const System& system, const std::vector<double>& x, std::vector<double>& y) const;
  void SolveConjugateGradients(
    const System& system, const std::vector<double>& rhs, std::vector<double>& x) const;

  /// The voxel of face-vector slot r, or r itself where empty.
  std::size_t VoxelOf(std::size_t r) const { return this->Packing.empty() ? r : this->Packing[r]; }

  std::array<int, 3> Extent;
  std::vector<std::size_t> Packing;
  int Channels;
  std::vector<System> Systems;
  std::size_t DiffusiveVoxels = 0;
};

} // namespace globalcube

#endif
