// SPDX-License-Identifier: BSD-3-Clause
#include "ProgressBar.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

#include <chrono>
#include <iomanip>
#include <iostream>

namespace globalcube
{
namespace cli
{

void AttachProgressBar(vtkAlgorithm* algorithm, const std::string& label)
{
  struct Bar
  {
    std::string Label;
    std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
    bool Shown = false;
    int Percent = -1;
  };
  auto* bar = new Bar{ label };
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(bar);
  callback->SetClientDataDeleteCallback([](void* data) { delete static_cast<Bar*>(data); });
  callback->SetCallback(
    [](vtkObject* caller, unsigned long event, void* clientData, void*)
    {
      auto* state = static_cast<Bar*>(clientData);
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - state->Start).count();
      if (event == vtkCommand::EndEvent)
      {
        if (state->Shown)
        {
          std::cerr << "\r" << state->Label << " done in " << std::fixed << std::setprecision(1)
                    << seconds << " s" << std::string(30, ' ') << "\n";
        }
        return;
      }
      if (seconds < 1.0)
      {
        return;
      }
      const double fraction = static_cast<vtkAlgorithm*>(caller)->GetProgress();
      if (static_cast<int>(100 * fraction) == state->Percent)
      {
        return;
      }
      state->Shown = true;
      state->Percent = static_cast<int>(100 * fraction);
      const int width = 30;
      const int filled = static_cast<int>(fraction * width);
      std::cerr << "\r" << state->Label << " [" << std::string(filled, '#')
                << std::string(width - filled, '.') << "] " << std::setw(3)
                << static_cast<int>(100 * fraction) << "% " << std::fixed << std::setprecision(1)
                << seconds << " s" << std::flush;
    });
  algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
  algorithm->AddObserver(vtkCommand::EndEvent, callback);
}

} // namespace cli
} // namespace globalcube
