// SPDX-License-Identifier: BSD-3-Clause
#include "CubeTables.h"

#include <cmath>
#include <stdexcept>

namespace globalcube
{
namespace
{
/**
 * Moments 1..3 of the chord length of a box with edges @p h along the unit vector @p d, averaged
 * over the box's shadow. With l the distance from a uniform point of the box to its exit along d,
 * the shadow integral of s^(n+1) is (n+1) times the volume integral of l^n, and
 * P(l > t) = prod_a (1 - t / T_a) for t < min T_a, T_a = h_a / |d_a|.
 */
std::array<double, 3> ChordMoments(const std::array<double, 3>& h, const std::array<double, 3>& d)
{
  std::array<double, 3> T{};
  double tMax = INFINITY;
  for (int a = 0; a < 3; ++a)
  {
    T[a] = std::fabs(d[a]) > 0.0 ? h[a] / std::fabs(d[a]) : INFINITY;
    tMax = std::fmin(tMax, T[a]);
  }
  // The survival function is a polynomial of degree <= 3 in t: 3-point Gauss-Legendre integrates
  // it, and t times it, exactly.
  const double nodes[3] = { -std::sqrt(0.6), 0.0, std::sqrt(0.6) };
  const double weights[3] = { 5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0 };
  double meanExit = 0.0;
  double meanExitSquared = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double t = 0.5 * tMax * (1.0 + nodes[i]);
    double survival = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      survival *= std::isinf(T[a]) ? 1.0 : 1.0 - t / T[a];
    }
    meanExit += 0.5 * tMax * weights[i] * survival;
    meanExitSquared += 0.5 * tMax * weights[i] * 2.0 * t * survival;
  }
  double projected = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    projected += std::fabs(d[a]) * h[(a + 1) % 3] * h[(a + 2) % 3];
  }
  const double meanChord = h[0] * h[1] * h[2] / projected;
  return { meanChord, 2.0 * meanChord * meanExit, 3.0 * meanChord * meanExitSquared };
}
} // namespace

CubeTables::CubeTables(
  int resolution, const std::array<double, 3>& spacing, const std::array<int, 3>& extent)
  : Resolution(resolution)
{
  if (resolution < 1)
  {
    throw std::invalid_argument("FrameBufferSize must be at least 1");
  }
  const std::array<double, 3> faceArea = { spacing[1] * spacing[2], spacing[0] * spacing[2],
    spacing[0] * spacing[1] };
  this->VoxelVolume = spacing[0] * spacing[1] * spacing[2];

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
          // Gauss quadrature from the moments: nodes are the roots of s^2 + b s + c, orthogonal
          // to 1 and s under the chord distribution.
          const std::array<double, 3> mu = ChordMoments(spacing, pixel.Direction);
          const double variance = mu[1] - mu[0] * mu[0];
          if (variance <= 1e-12 * mu[0] * mu[0])
          {
            pixel.ChordNode = { mu[0], mu[0] };
            pixel.ChordWeight = { 1.0, 0.0 };
          }
          else
          {
            const double b = (mu[0] * mu[1] - mu[2]) / variance;
            const double c0 = -mu[1] - b * mu[0];
            const double root = std::sqrt(std::fmax(0.0, 0.25 * b * b - c0));
            pixel.ChordNode = { -0.5 * b - root, -0.5 * b + root };
            const double w0 = (pixel.ChordNode[1] - mu[0]) / (pixel.ChordNode[1] - pixel.ChordNode[0]);
            pixel.ChordWeight = { w0, 1.0 - w0 };
          }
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
  this->TemplateOffset.push_back(0);
  for (CubePixel& pixel : this->Pixels)
  {
    std::array<double, 3> tNext{};
    std::array<double, 3> tDelta{};
    for (int a = 0; a < 3; ++a)
    {
      const double d = std::fabs(pixel.Direction[a]);
      tDelta[a] = d > 0.0 ? spacing[a] / d : INFINITY;
      tNext[a] = 0.5 * tDelta[a];
    }
    double t = std::fmin(tNext[0], std::fmin(tNext[1], tNext[2]));
    this->ReceiverExit.push_back(t);
    double exitShares = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      exitShares += tNext[a] == t ? pixel.FaceShare[a] : 0.0;
    }
    for (int a = 0; a < 3; ++a)
    {
      pixel.ExitShare[a] = tNext[a] == t ? pixel.FaceShare[a] / exitShares : 0.0;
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
      this->Steps.push_back({ static_cast<float>(tExit - t), mask });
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
