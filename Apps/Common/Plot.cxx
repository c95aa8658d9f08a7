// SPDX-License-Identifier: BSD-3-Clause
#include "Plot.h"

#include "Files.h"

#include "vtkGlobalCubeOffscreenWindow.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace globalcube
{
namespace cli
{

Plot ConvergencePlot(const std::vector<int>& levels, const std::vector<double>& seconds,
  const std::vector<double>& updates)
{
  Plot plot("Relaxation: the update per step and level", "seconds (cumulative)",
    "largest relative face update", Plot::Axes::LogY);
  double elapsed = 0.0;
  for (std::size_t step = 0; step < levels.size(); ++step)
  {
    elapsed += seconds[step];
    if (std::isnan(updates[step]))
    {
      continue; // a row of the setup: its time, and no update
    }
    const std::string name = "level " + std::to_string(levels[step]);
    if (plot.Series.empty() || plot.Series.back().Name != name)
    {
      plot.Series.push_back({ name, {}, {} });
    }
    plot.Series.back().X.push_back(elapsed);
    // A log axis shows no zero: an exact fixed point is drawn at 1e-12.
    plot.Series.back().Y.push_back(std::max(updates[step], 1e-12));
  }
  return plot;
}

void Plot::Write(const std::string& path) const
{
  std::string error;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> window;
  window.TakeReference(vtkGlobalCubeOffscreenWindow::NewHeadless(
    vtkGlobalCubeOffscreenWindow::SOFTWARE, 800, 600, &error));
  if (!window)
  {
    throw std::runtime_error("no headless OpenGL window for the plot: " + error);
  }
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(window);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(this->Title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(this->XLabel);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(this->YLabel);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(this->LogX);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(this->LogY);
  static const unsigned char colours[][3] = { { 31, 119, 180 }, { 214, 39, 40 }, { 44, 160, 44 },
    { 148, 103, 189 }, { 255, 127, 14 } };
  int index = 0;
  for (const PlotSeries& series : this->Series)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x;
    x->SetName("x");
    vtkNew<vtkDoubleArray> y;
    y->SetName(series.Name.c_str());
    for (std::size_t n = 0; n < series.X.size(); ++n)
    {
      x->InsertNextValue(series.X[n]);
      y->InsertNextValue(series.Y[n]);
    }
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* plot = chart->AddPlot(series.Points ? vtkChart::POINTS : vtkChart::LINE);
    plot->SetInputData(table, 0, 1);
    const unsigned char* colour = colours[index++ % 5];
    plot->SetColor(colour[0], colour[1], colour[2], 255);
    plot->SetWidth(2.0);
  }
  window->Render();
  WritePng(window, path);
}

} // namespace cli
} // namespace globalcube
