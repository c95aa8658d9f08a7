// SPDX-License-Identifier: BSD-3-Clause
#include "CubeTables.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace globalcube
{
namespace
{
/**
 * Moments 0..5 of the chord length of a box with edges @p h along the unit vector @p d, averaged
 * over the box's shadow. With l the distance from a uniform point of the box to its exit along d,
 * the shadow integral of s^(n+1) is (n+1) times the volume integral of l^n, and
 * P(l > t) = prod_a (1 - t / T_a) for t < min T_a, T_a = h_a / |d_a|.
 */
std::array<double, 6> ChordMoments(const std::array<double, 3>& h, const std::array<double, 3>& d)
{
  std::array<double, 3> T{};
  double tMax = INFINITY;
  for (int a = 0; a < 3; ++a)
  {
    T[a] = std::fabs(d[a]) > 0.0 ? h[a] / std::fabs(d[a]) : INFINITY;
    tMax = std::fmin(tMax, T[a]);
  }
  // E[l^n] = integral of n t^(n-1) P(l > t): a polynomial of degree <= n + 2 <= 6 in t, which
  // 4-point Gauss-Legendre integrates exactly.
  const double nodes[4] = { -0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
    0.8611363115940526 };
  const double weights[4] = { 0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
    0.3478548451374538 };
  std::array<double, 5> exitMoments = { 1.0, 0.0, 0.0, 0.0, 0.0 };
  for (int i = 0; i < 4; ++i)
  {
    const double t = 0.5 * tMax * (1.0 + nodes[i]);
    double survival = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      survival *= std::isinf(T[a]) ? 1.0 : 1.0 - t / T[a];
    }
    for (int n = 1; n <= 4; ++n)
    {
      exitMoments[n] += 0.5 * tMax * weights[i] * n * std::pow(t, n - 1) * survival;
    }
  }
  double projected = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    projected += std::fabs(d[a]) * h[(a + 1) % 3] * h[(a + 2) % 3];
  }
  const double meanChord = h[0] * h[1] * h[2] / projected;
  std::array<double, 6> moments{};
  moments[0] = 1.0;
  for (int n = 0; n <= 4; ++n)
  {
    moments[n + 1] = (n + 1) * meanChord * exitMoments[n];
  }
  return moments;
}

/**
 * Gauss quadrature with @p nodes (1..3) points for the measure with moments @p mu (in units of the
 * mean chord): the nodes are the roots of the monic polynomial orthogonal to 1, s, ..., s^(n-1).
 * Returns false when the measure has fewer support points (the system is singular) or the roots
 * are not real and inside the support.
 */
bool GaussFromMoments(const std::array<double, 6>& mu, int nodes, double support,
  std::array<double, 3>& node, std::array<double, 3>& weight)
{
  node = { 0.0, 0.0, 0.0 };
  weight = { 0.0, 0.0, 0.0 };
  if (nodes == 1)
  {
    node[0] = mu[1];
    weight[0] = 1.0;
    return true;
  }
  if (nodes == 2)
  {
    const double variance = mu[2] - mu[1] * mu[1];
    if (!(variance > 1e-10))
    {
      return false;
    }
    const double b = (mu[1] * mu[2] - mu[3]) / variance;
    const double c = -mu[2] - b * mu[1];
    const double discriminant = 0.25 * b * b - c;
    if (!(discriminant > 0.0))
    {
      return false;
    }
    node[0] = -0.5 * b - std::sqrt(discriminant);
    node[1] = -0.5 * b + std::sqrt(discriminant);
  }
  else
  {
    // p(s) = s^3 + c2 s^2 + c1 s + c0 with mu[j+3] + c2 mu[j+2] + c1 mu[j+1] + c0 mu[j] = 0.
    double A[3][4];
    for (int j = 0; j < 3; ++j)
    {
      A[j][0] = mu[j];
      A[j][1] = mu[j + 1];
      A[j][2] = mu[j + 2];
      A[j][3] = -mu[j + 3];
    }
    for (int col = 0; col < 3; ++col) // Gaussian elimination with partial pivoting
    {
      int pivot = col;
      for (int row = col + 1; row < 3; ++row)
      {
        pivot = std::fabs(A[row][col]) > std::fabs(A[pivot][col]) ? row : pivot;
      }
      if (std::fabs(A[pivot][col]) < 1e-12)
      {
        return false;
      }
      for (int k = 0; k < 4; ++k)
      {
        std::swap(A[col][k], A[pivot][k]);
      }
      for (int row = 0; row < 3; ++row)
      {
        if (row != col)
        {
          const double factor = A[row][col] / A[col][col];
          for (int k = col; k < 4; ++k)
          {
            A[row][k] -= factor * A[col][k];
          }
        }
      }
    }
    const double c0 = A[0][3] / A[0][0], c1 = A[1][3] / A[1][1], c2 = A[2][3] / A[2][2];
    // The three real roots of the cubic (trigonometric form).
    const double p = c1 - c2 * c2 / 3.0;
    const double q = 2.0 * c2 * c2 * c2 / 27.0 - c2 * c1 / 3.0 + c0;
    if (!(p < 0.0))
    {
      return false;
    }
    const double r = 2.0 * std::sqrt(-p / 3.0);
    const double argument = 3.0 * q / (p * r);
    if (!(std::fabs(argument) <= 1.0))
    {
      return false;
    }
    const double phi = std::acos(argument) / 3.0;
    for (int k = 0; k < 3; ++k)
    {
      node[k] = r * std::cos(phi - 2.0 * M_PI * k / 3.0) - c2 / 3.0;
    }
    std::sort(node.begin(), node.end());
  }
  for (int k = 0; k < nodes; ++k)
  {
    if (!(node[k] >= -1e-9 && node[k] <= support * (1.0 + 1e-9)))
    {
      return false;
    }
  }
  // Weights: sum_k w_k node_k^j = mu_j for j < nodes (Lagrange form).
  for (int k = 0; k < nodes; ++k)
  {
    // w_k = integral of prod_{i != k} (s - node_i) / (node_k - node_i)
    double numerator[3] = { 1.0, 0.0, 0.0 }; // polynomial coefficients, low to high
    double denominator = 1.0;
    int degree = 0;
    for (int i = 0; i < nodes; ++i)
    {
      if (i == k)
      {
        continue;
      }
      for (int e = degree + 1; e > 0; --e)
      {
        numerator[e] = numerator[e - 1] - node[i] * numerator[e];
      }
      numerator[0] *= -node[i];
      ++degree;
      denominator *= node[k] - node[i];
    }
    double integral = 0.0;
    for (int e = 0; e <= degree; ++e)
    {
      integral += numerator[e] * mu[e];
    }
    weight[k] = integral / denominator;
    if (!(weight[k] > 0.0))
    {
      return false;
    }
  }
  return true;
}
/// The chord distribution's Gauss quadrature for @p pixel of a voxel of @p shape times @p size:
/// 3 points where the distribution has them, fewer for degenerate directions (along an axis every
/// chord is the same).
void SetChordQuadrature(CubePixel& pixel, const std::array<double, 3>& shape, double size)
{
  const std::array<double, 6> moments = ChordMoments(shape, pixel.Direction);
  const double meanChord = moments[1];
  std::array<double, 6> scaled{};
  for (int n = 0; n < 6; ++n)
  {
    scaled[n] = moments[n] / std::pow(meanChord, n);
  }
  // The longest chord (through the centre) bounds the support of the distribution.
  double longest = INFINITY;
  for (int a = 0; a < 3; ++a)
  {
    if (std::fabs(pixel.Direction[a]) > 0.0)
    {
      longest = std::fmin(longest, shape[a] / std::fabs(pixel.Direction[a]));
    }
  }
  for (int points = 3; points >= 1; --points)
  {
    if (GaussFromMoments(scaled, points, longest / meanChord, pixel.ChordNode, pixel.ChordWeight))
    {
      break;
    }
  }
  for (double& node : pixel.ChordNode)
  {
    node *= meanChord * size;
  }
}

} // namespace

CubeTables::CubeTables(
  int resolution, const std::array<double, 3>& spacing, const std::array<int, 3>& extent)
  : Resolution(resolution)
  , Spacing(spacing)
{
  static std::atomic<std::uint64_t> identities(0);
  this->Identity = ++identities;
  if (resolution < 1)
  {
    throw std::invalid_argument("FrameBufferSize must be at least 1");
  }
  const std::array<double, 3> faceArea = { spacing[1] * spacing[2], spacing[0] * spacing[2],
    spacing[0] * spacing[1] };
  this->VoxelVolume = spacing[0] * spacing[1] * spacing[2];
  // Decisions on the voxel's geometry (quadrature points, crossing ties) are taken on its shape,
  // the spacing divided by its largest edge, so that they do not depend on its size.
  const double size = std::fmax(spacing[0], std::fmax(spacing[1], spacing[2]));
  const std::array<double, 3> shape = { spacing[0] / size, spacing[1] / size, spacing[2] / size };

  // Distance correction: the solid angle of pixel (u, v) on a face of the unit cube is
  // (2/R)^2 / (1 + u^2 + v^2)^(3/2); the sum is renormalised to exactly 4 pi.
  const int R = resolution;
  double totalSolidAngle = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = -1; side <= 1; side += 2)
    {
      const int uAxis = (axis + 1) % 3;
      const int vAxis = (axis + 2) % 3;
      for (int j = 0; j < R; ++j)
      {
        for (int i = 0; i < R; ++i)
        {
          const double u = -1.0 + (2.0 * i + 1.0) / R;
          const double v = -1.0 + (2.0 * j + 1.0) / R;
          const double r2 = 1.0 + u * u + v * v;
          const double norm = std::sqrt(r2);
          CubePixel pixel{};
          pixel.Direction[axis] = side / norm;
          pixel.Direction[uAxis] = u / norm;
          pixel.Direction[vAxis] = v / norm;
          pixel.SolidAngle = (2.0 / R) * (2.0 / R) / (r2 * norm);
          totalSolidAngle += pixel.SolidAngle;

          double projected = 0.0;
          for (int a = 0; a < 3; ++a)
          {
            projected += std::fabs(pixel.Direction[a]) * faceArea[a];
          }
          pixel.ProjectedArea = projected;
          pixel.MeanChord = this->VoxelVolume / projected;
          SetChordQuadrature(pixel, shape, size);
          for (int a = 0; a < 3; ++a)
          {
            const bool positive = pixel.Direction[a] > 0.0;
            pixel.FaceShare[a] = std::fabs(pixel.Direction[a]) * faceArea[a] / projected;
            pixel.ReceivingFace[a] = static_cast<std::uint8_t>(2 * a + (positive ? 1 : 0));
            pixel.SourceFace[a] = static_cast<std::uint8_t>(2 * a + (positive ? 0 : 1));
          }
          this->Pixels.push_back(pixel);
        }
      }
    }
  }
  for (CubePixel& pixel : this->Pixels)
  {
    pixel.SolidAngle *= 4.0 * M_PI / totalSolidAngle;
  }

  // Traversal templates (exact voxel traversal, Amanatides & Woo): every ray starts at a voxel
  // centre, so the sequence of crossings is the same for every receiver; only where it leaves the
  // grid differs. A template ends once it has stepped extent[a] times along some axis, after which
  // every receiver's ray is outside the grid.
  // The crossings are computed for the voxel's shape (largest edge 1) and scaled, so that ties
  // (crossings through an edge or a corner) are decided the same way for any voxel size.
  this->TemplateOffset.push_back(0);
  for (CubePixel& pixel : this->Pixels)
  {
    std::array<double, 3> tNext{};
    std::array<double, 3> tDelta{};
    for (int a = 0; a < 3; ++a)
    {
      const double d = std::fabs(pixel.Direction[a]);
      tDelta[a] = d > 0.0 ? shape[a] / d : INFINITY;
      tNext[a] = 0.5 * tDelta[a];
    }
    double t = std::fmin(tNext[0], std::fmin(tNext[1], tNext[2]));
    this->ReceiverExit.push_back(t * size);
    pixel.ExitMask = 0;
    for (int a = 0; a < 3; ++a)
    {
      pixel.ExitMask |= tNext[a] == t ? 1u << a : 0u;
    }
    std::array<int, 3> stepped = { 0, 0, 0 };
    for (;;)
    {
      std::uint32_t mask = 0;
      for (int a = 0; a < 3; ++a)
      {
        if (tNext[a] == t)
        {
          mask |= 1u << a;
          tNext[a] += tDelta[a];
          ++stepped[a];
        }
      }
      const double tExit = std::fmin(tNext[0], std::fmin(tNext[1], tNext[2]));
      this->Steps.push_back({ static_cast<float>((tExit - t) * size), mask });
      t = tExit;
      if (stepped[0] >= extent[0] || stepped[1] >= extent[1] || stepped[2] >= extent[2])
      {
        break;
      }
    }
    this->TemplateOffset.push_back(this->Steps.size());
  }
}

} // namespace globalcube
