// SPDX-License-Identifier: BSD-3-Clause
#include "DiffusionPreconditioner.h"

#include "CellModel.h"
#include "Medium.h"

#include <cmath>

namespace globalcube
{
namespace
{
/// Conjugate gradients stop at this residual relative to the right-hand side: flexible GMRES
/// needs the correction's direction, not its last digits.
constexpr double DiffusionTolerance = 1e-3;
/// Responses to a uniform field below this are no diffusive field (nothing scatters).
constexpr double SmallestResponse = 1e-6;

double Dot(const std::vector<double>& a, const std::vector<double>& b)
{
  double sum = 0.0;
  for (std::size_t n = 0; n < a.size(); ++n)
  {
    sum += a[n] * b[n];
  }
  return sum;
}
} // namespace

DiffusionPreconditioner::DiffusionPreconditioner(const Medium& medium, const CellModel& cell)
  : Extent(medium.GetExtent())
  , Channels(medium.GetNumberOfChannels())
  , Systems(medium.GetNumberOfChannels())
{
  const std::size_t voxels = medium.GetNumberOfVoxels();
  const std::array<double, 3>& h = medium.GetSpacing();
  const std::array<std::size_t, 3> stride = { 1, static_cast<std::size_t>(this->Extent[0]),
    static_cast<std::size_t>(this->Extent[0]) * this->Extent[1] };
  for (int c = 0; c < this->Channels; ++c)
  {
    System& system = this->Systems[c];
    std::vector<double> transport(voxels, 0.0); // sigma_tr of diffusive voxels, 0 elsewhere
    std::vector<double> absorption(voxels, 0.0);
    system.SourceWeight.assign(voxels, 0.0);
    for (std::size_t x = 0; x < voxels; ++x)
    {
      const std::size_t m = x * this->Channels + c;
      const double sigma = medium.Extinction[m];
      const double albedo = medium.Albedo[m];
      if (!(sigma > 0.0 && std::isfinite(sigma) && albedo > 0.0))
      {
        continue;
      }
      // Q: the faces of the voxel lit by nothing but its own unit emission.
      CellUpdate lone;
      cell.Update({ sigma, albedo, 1.0, medium.Anisotropy[m] }, CellModel::Gather(), lone);
      double gain = 0.0;
      for (double face : lone.Faces)
      {
        gain += face / FaceCount;
      }
      const double response = 1.0 - gain * (1.0 - albedo);
      if (!(response > SmallestResponse))
      {
        continue;
      }
      transport[x] = sigma * (1.0 - albedo * medium.Anisotropy[m]);
      absorption[x] = sigma * (1.0 - response) / response;
      system.SourceWeight[x] = sigma;
      ++this->DiffusiveVoxels;
    }
    system.Diagonal.assign(voxels, 0.0);
    for (int d = 0; d < 3; ++d)
    {
      system.Conductance[d].assign(voxels, 0.0);
    }
    std::size_t x = 0;
    for (int k = 0; k < this->Extent[2]; ++k)
    {
      for (int j = 0; j < this->Extent[1]; ++j)
      {
        for (int i = 0; i < this->Extent[0]; ++i, ++x)
        {
          if (transport[x] == 0.0)
          {
            system.Diagonal[x] = 1.0; // delta = 0: its right-hand side is 0
            continue;
          }
          system.Diagonal[x] += absorption[x];
          const std::array<int, 3> index = { i, j, k };
          for (int d = 0; d < 3; ++d)
          {
            const double vacuum = 1.0 / (h[d] * (1.5 * h[d] * transport[x] + 2.0));
            // The neighbour below along d, counted from x (the pair's conductance is stored once,
            // at the lower voxel); the one above, where it is not diffusive, from x alone.
            if (index[d] == 0 || transport[x - stride[d]] == 0.0)
            {
              system.Diagonal[x] += vacuum;
            }
            else
            {
              const double conductance =
                1.0 / (1.5 * h[d] * h[d] * (transport[x] + transport[x - stride[d]]));
              system.Conductance[d][x - stride[d]] = conductance;
              system.Diagonal[x] += conductance;
              system.Diagonal[x - stride[d]] += conductance;
            }
            if (index[d] == this->Extent[d] - 1 || transport[x + stride[d]] == 0.0)
            {
              system.Diagonal[x] += vacuum;
            }
          }
        }
      }
    }
  }
}

void DiffusionPreconditioner::Multiply(
  const System& system, const std::vector<double>& x, std::vector<double>& y) const
{
  const std::array<std::size_t, 3> stride = { 1, static_cast<std::size_t>(this->Extent[0]),
    static_cast<std::size_t>(this->Extent[0]) * this->Extent[1] };
  for (std::size_t n = 0; n < x.size(); ++n)
  {
    y[n] = system.Diagonal[n] * x[n];
  }
  for (int d = 0; d < 3; ++d)
  {
    const std::vector<double>& conductance = system.Conductance[d];
    for (std::size_t n = 0; n + stride[d] < x.size(); ++n)
    {
      // Zero where n has no diffusive neighbour above it along d (also across the grid's rows).
      const double c = conductance[n];
      if (c != 0.0)
      {
        y[n] -= c * x[n + stride[d]];
        y[n + stride[d]] -= c * x[n];
      }
    }
  }
}

/// Jacobi-preconditioned conjugate gradients from 0.
void DiffusionPreconditioner::SolveConjugateGradients(
  const System& system, const std::vector<double>& rhs, std::vector<double>& x) const
{
  const std::size_t size = rhs.size();
  x.assign(size, 0.0);
  std::vector<double> r = rhs;
  std::vector<double> z(size), p(size), q(size);
  for (std::size_t n = 0; n < size; ++n)
  {
    z[n] = r[n] / system.Diagonal[n];
  }
  p = z;
  double rz = Dot(r, z);
  const double target = DiffusionTolerance * DiffusionTolerance * Dot(rhs, rhs);
  const int maximum = 10 * (this->Extent[0] + this->Extent[1] + this->Extent[2]) + 100;
  for (int iteration = 0; iteration < maximum && Dot(r, r) > target && rz > 0.0; ++iteration)
  {
    this->Multiply(system, p, q);
    const double alpha = rz / Dot(p, q);
    for (std::size_t n = 0; n < size; ++n)
    {
      x[n] += alpha * p[n];
      r[n] -= alpha * q[n];
      z[n] = r[n] / system.Diagonal[n];
    }
    const double rzNext = Dot(r, z);
    const double beta = rzNext / rz;
    rz = rzNext;
    for (std::size_t n = 0; n < size; ++n)
    {
      p[n] = z[n] + beta * p[n];
    }
  }
}

void DiffusionPreconditioner::Apply(const std::vector<double>& v, std::vector<double>& z) const
{
  z = v;
  if (this->DiffusiveVoxels == 0)
  {
    return;
  }
  const std::size_t voxels = this->Systems[0].Diagonal.size();
  const std::size_t slots = v.size() / (FaceCount * this->Channels);
  std::vector<double> rhs(voxels);
  std::vector<double> delta;
  for (int c = 0; c < this->Channels; ++c)
  {
    const System& system = this->Systems[c];
    for (std::size_t r = 0; r < slots; ++r)
    {
      double mean = 0.0;
      for (int f = 0; f < FaceCount; ++f)
      {
        mean += v[(r * FaceCount + f) * this->Channels + c];
      }
      const std::size_t x = this->VoxelOf(r);
      rhs[x] = system.SourceWeight[x] * mean / FaceCount;
    }
    this->SolveConjugateGradients(system, rhs, delta);
    for (std::size_t r = 0; r < slots; ++r)
    {
      for (int f = 0; f < FaceCount; ++f)
      {
        z[(r * FaceCount + f) * this->Channels + c] += delta[this->VoxelOf(r)];
      }
    }
  }
}

} // namespace globalcube
