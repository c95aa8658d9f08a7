// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the tests of the core and those above it: reading the reference CSV files
// (Testing/Data/Reference) and solving scenes.
#ifndef globalcube_CoreTestHelpers_h
#define globalcube_CoreTestHelpers_h

#include "FlatSolver.h"
#include "SceneLibrary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace globalcube
{
namespace test
{

/// A reference table: one map column name -> value per row. Fails the test if the file is missing.
inline std::vector<std::map<std::string, double>> ReadReference(const std::string& file)
{
  const std::string path = std::string(GLOBALCUBE_REFERENCE_DIR) + "/" + file;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "missing reference file " << path;
  std::vector<std::map<std::string, double>> rows;
  std::string line;
  std::vector<std::string> header;
  if (std::getline(in, line))
  {
    std::stringstream names(line);
    std::string name;
    while (std::getline(names, name, ','))
    {
      header.push_back(name);
    }
  }
  while (std::getline(in, line))
  {
    if (line.empty())
    {
      continue;
    }
    std::stringstream values(line);
    std::string value;
    std::map<std::string, double> row;
    for (const std::string& name : header)
    {
      std::getline(values, value, ',');
      row[name] = std::stod(value);
    }
    rows.push_back(row);
  }
  EXPECT_FALSE(rows.empty()) << "no rows in " << path;
  return rows;
}

/// The flat solve of @p medium on @p backend (the CPU backend by default).
inline SolverResult Solve(const Medium& medium, int frameBufferSize, double tolerance = 1e-5,
  const SweepOperatorFactory& backend = SweepOperatorFactory())
{
  SolverSettings settings;
  settings.FrameBufferSize = frameBufferSize;
  settings.ConvergenceTolerance = tolerance;
  SolverResult result;
  EXPECT_TRUE(FlatSolver(medium, settings).Solve(result, FlatSolver::ProgressCallback(), backend));
  return result;
}

/// Mean of a per-voxel array (channel 0) over the voxels whose centres lie in a box.
inline double BoxMean(const Medium& medium, const std::vector<float>& values,
  const std::array<double, 6>& box, int channels = 1)
{
  const std::array<int, 3>& n = medium.GetExtent();
  const std::array<double, 3>& h = medium.GetSpacing();
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        const double x = (i + 0.5) * h[0], y = (j + 0.5) * h[1], z = (k + 0.5) * h[2];
        if (x >= box[0] - 1e-9 && x <= box[1] + 1e-9 && y >= box[2] - 1e-9 && y <= box[3] + 1e-9 &&
          z >= box[4] - 1e-9 && z <= box[5] + 1e-9)
        {
          sum += values[medium.Index(i, j, k) * channels];
          ++count;
        }
      }
    }
  }
  EXPECT_GT(count, 0);
  return sum / count;
}

/// emitted - absorbed - escaped, relative to emitted, channel 0.
inline double EnergyImbalance(const SolverResult& result)
{
  return std::fabs(result.EmittedPower[0] - result.AbsorbedPower[0] - result.EscapedPower[0]) /
    result.EmittedPower[0];
}

} // namespace test
} // namespace globalcube

#endif
