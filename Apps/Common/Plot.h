// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Plot.h
 * Line plots of the studies and of a run's convergence (vtkChartXY), rendered on the headless
 * window and written as PNG.
 */
#ifndef globalcube_Plot_h
#define globalcube_Plot_h

#include <string>
#include <utility>
#include <vector>

namespace globalcube
{
namespace cli
{

struct PlotSeries
{
  std::string Name;
  std::vector<double> X;
  std::vector<double> Y;
  bool Points = false; ///< markers only, no line
};

struct Plot
{
  /// Which axes are logarithmic.
  enum class Axes
  {
    Linear,
    LogY,
    LogLog
  };

  Plot() = default;
  Plot(std::string title, std::string xLabel, std::string yLabel, Axes axes)
    : Title(std::move(title))
    , XLabel(std::move(xLabel))
    , YLabel(std::move(yLabel))
    , LogX(axes == Axes::LogLog)
    , LogY(axes != Axes::Linear)
  {
  }

  std::string Title;
  std::string XLabel;
  std::string YLabel;
  bool LogX = false;
  bool LogY = false;
  std::vector<PlotSeries> Series;

  /// Render on the headless window and write @p path (PNG); throws std::runtime_error.
  void Write(const std::string& path) const;
};

/**
 * The convergence of a run, the paper's Table 1 as a plot: the largest relative face update of
 * each relaxation step against the cumulative seconds, a series per level. @p levels, @p seconds
 * and @p updates are per step.
 */
Plot ConvergencePlot(const std::vector<int>& levels, const std::vector<double>& seconds,
  const std::vector<double>& updates);

} // namespace cli
} // namespace globalcube

#endif
