// SPDX-License-Identifier: BSD-3-Clause
#include "HalfSpace.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace globalcube
{
namespace HalfSpace
{
namespace
{
/// Gauss-Legendre nodes and weights on [0, 1].
struct Quadrature
{
  std::vector<double> Nodes;
  std::vector<double> Weights;
};

Quadrature GaussLegendre(int n)
{
  Quadrature rule;
  rule.Nodes.resize(n);
  rule.Weights.resize(n);
  for (int i = 0; i < n; ++i)
  {
    // Newton on P_n from the Chebyshev estimate of its i-th root.
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration)
    {
      double p = 1.0;
      double previous = 0.0;
      for (int k = 1; k <= n; ++k)
      {
        const double next = ((2.0 * k - 1.0) * x * p - (k - 1.0) * previous) / k;
        previous = p;
        p = next;
      }
      derivative = n * (x * p - previous) / (x * x - 1.0);
      const double step = p / derivative;
      x -= step;
      if (std::fabs(step) < 1e-15)
      {
        break;
      }
    }
    rule.Nodes[i] = 0.5 * (1.0 - x);
    rule.Weights[i] = 1.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

/// The quadrature of H's integral over theta (in sqrt(theta)) and of its moment over mu.
const Quadrature& ThetaRule()
{
  static const Quadrature rule = GaussLegendre(64);
  return rule;
}

const Quadrature& MuRule()
{
  static const Quadrature rule = GaussLegendre(16);
  return rule;
}

void CheckAlbedo(double albedo)
{
  if (!(albedo >= 0.0 && albedo <= 1.0))
  {
    throw std::invalid_argument(
      "HalfSpace: the albedo must be in [0, 1], not " + std::to_string(albedo));
  }
}

std::array<float, EscapeTableNodes> MakeEscapeTable()
{
  std::array<float, EscapeTableNodes> table{};
  table.front() = static_cast<float>(std::sqrt(3.0) / 4.0);
  table.back() = static_cast<float>(2.0 * (1.0 - std::log(2.0)) / 3.0);
  for (int i = 1; i + 1 < EscapeTableNodes; ++i)
  {
    const double s = static_cast<double>(i) / (EscapeTableNodes - 1);
    const double albedo = 1.0 - s * s;
    const double reflected = SphericalAlbedo(albedo);
    table[i] = static_cast<float>(reflected * s / (albedo * (1.0 - reflected)));
  }
  return table;
}
} // namespace

double H(double albedo, double mu)
{
  CheckAlbedo(albedo);
  if (!(mu >= 0.0 && mu <= 1.0))
  {
    throw std::invalid_argument("HalfSpace::H: mu must be in [0, 1], not " + std::to_string(mu));
  }
  // theta = (pi / 2) u^2: the integrand's ln(theta^2 / 3) at theta -> 0 (a = 1) becomes u ln u.
  const Quadrature& rule = ThetaRule();
  double integral = 0.0;
  for (std::size_t i = 0; i < rule.Nodes.size(); ++i)
  {
    const double u = rule.Nodes[i];
    const double theta = 0.5 * M_PI * u * u;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    integral +=
      M_PI * u * rule.Weights[i] * std::log1p(-albedo * theta * c / s) / (c * c + mu * mu * s * s);
  }
  return std::exp(-mu / M_PI * integral);
}

double SphericalAlbedo(double albedo)
{
  CheckAlbedo(albedo);
  const Quadrature& rule = MuRule();
  double moment = 0.0;
  for (std::size_t i = 0; i < rule.Nodes.size(); ++i)
  {
    moment += rule.Weights[i] * rule.Nodes[i] * H(albedo, rule.Nodes[i]);
  }
  return 1.0 - 2.0 * std::sqrt(1.0 - albedo) * moment;
}

const std::array<float, EscapeTableNodes>& EscapeTable()
{
  static const std::array<float, EscapeTableNodes> table = MakeEscapeTable();
  return table;
}

double EscapeProbability(double albedo)
{
  const std::array<float, EscapeTableNodes>& table = EscapeTable();
  const double s = std::sqrt(std::fmax(0.0, 1.0 - albedo));
  const double x = s * (EscapeTableNodes - 1);
  const int i = std::min(static_cast<int>(x), EscapeTableNodes - 2);
  const double t = x - i;
  return s * (table[i] + t * (table[i + 1] - table[i]));
}
} // namespace HalfSpace
} // namespace globalcube
