// SPDX-License-Identifier: BSD-3-Clause
// The progress a run of the filter reports (ProgressPlan.h): it only goes forward, takes at least
// ten values and never stands still for a quarter of the run, and keeps up with the time -- half
// the bar is not reached before 30% of the run -- on the CPU backend, the OpenGL one (software
// renderer) and Auto, flat and hierarchical.
#include "vtkGlobalCubeRadiosity.h"
#include "vtkGlobalCubeScene.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <set>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

struct ProgressEvent
{
  double Seconds;
  double Fraction;
};

/// The progress events of one run of the filter, timed from its start.
struct ProgressRecord
{
  std::vector<ProgressEvent> Events;
  double WallSeconds = 0.0;
  Clock::time_point Start;
};

/// A scene that takes a few seconds: haze-block at 16^3, R = 8.
ProgressRecord RecordRun(int backend, int levels)
{
  vtkNew<vtkGlobalCubeScene> scene;
  scene->SetSceneName("haze-block");
  scene->SetSize(16);
  scene->Update();
  vtkNew<vtkGlobalCubeRadiosity> filter;
  filter->SetInputConnection(scene->GetOutputPort());
  filter->SetFrameBufferSize(8);
  filter->SetHierarchyLevels(levels);
  filter->SetBackend(backend);
  if (backend == vtkGlobalCubeRadiosity::OPENGL)
  {
    filter->SetDeviceToSoftware(); // the same on every machine
  }

  ProgressRecord record;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&record);
  observer->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      ProgressRecord& run = *static_cast<ProgressRecord*>(clientData);
      const double seconds = std::chrono::duration<double>(Clock::now() - run.Start).count();
      run.Events.push_back({ seconds, *static_cast<double*>(callData) });
    });
  filter->AddObserver(vtkCommand::ProgressEvent, observer);
  record.Start = Clock::now();
  filter->Update();
  record.WallSeconds = std::chrono::duration<double>(Clock::now() - record.Start).count();
  return record;
}

void ExpectProgressInProportionToTime(int backend, int levels)
{
  const ProgressRecord run = RecordRun(backend, levels);
  ASSERT_FALSE(run.Events.empty());
  std::set<double> distinct;
  double firstHalf = -1.0;
  double longestGap = run.Events.front().Seconds;
  double previous = 0.0;
  for (std::size_t n = 0; n < run.Events.size(); ++n)
  {
    const ProgressEvent& event = run.Events[n];
    EXPECT_GE(event.Fraction, previous) << "event " << n << " at " << event.Seconds << " s";
    previous = event.Fraction;
    distinct.insert(event.Fraction);
    if (firstHalf < 0.0 && event.Fraction >= 0.5)
    {
      firstHalf = event.Seconds;
    }
    if (n > 0)
    {
      longestGap = std::max(longestGap, event.Seconds - run.Events[n - 1].Seconds);
    }
  }
  longestGap = std::max(longestGap, run.WallSeconds - run.Events.back().Seconds);
  const double halfShare = firstHalf / run.WallSeconds;
  std::cout << vtkGlobalCubeRadiosity::GetBackendName(backend) << ", HierarchyLevels " << levels
            << ": " << run.Events.size() << " events, " << distinct.size()
            << " distinct fractions in " << std::setprecision(3) << run.WallSeconds
            << " s; first >= 0.5 at " << halfShare << " of the run; longest gap "
            << longestGap / run.WallSeconds << " of the run" << std::endl;
  EXPECT_EQ(run.Events.back().Fraction, 1.0);
  EXPECT_GE(distinct.size(), 10u);
  EXPECT_GE(halfShare, 0.3);
  EXPECT_LE(longestGap, 0.25 * run.WallSeconds);
}
} // namespace

TEST(RadiosityProgress, CPU)
{
  ExpectProgressInProportionToTime(vtkGlobalCubeRadiosity::CPU, 0);
}

TEST(RadiosityProgress, CPUHierarchy)
{
  ExpectProgressInProportionToTime(vtkGlobalCubeRadiosity::CPU, 2);
}

TEST(RadiosityProgress, OpenGL)
{
  ExpectProgressInProportionToTime(vtkGlobalCubeRadiosity::OPENGL, 0);
}

TEST(RadiosityProgress, OpenGLHierarchy)
{
  ExpectProgressInProportionToTime(vtkGlobalCubeRadiosity::OPENGL, 2);
}

TEST(RadiosityProgress, Auto)
{
  ExpectProgressInProportionToTime(vtkGlobalCubeRadiosity::AUTO, 0);
}

TEST(RadiosityProgress, AutoHierarchy)
{
  ExpectProgressInProportionToTime(vtkGlobalCubeRadiosity::AUTO, 2);
}
