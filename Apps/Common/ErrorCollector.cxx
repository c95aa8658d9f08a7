// SPDX-License-Identifier: BSD-3-Clause
#include "ErrorCollector.h"

#include "UsageError.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

#include <vector>

namespace globalcube
{
namespace cli
{

struct ErrorCollector::Internals
{
  std::vector<std::string> Messages;
  vtkNew<vtkCallbackCommand> Callback;
};

ErrorCollector::ErrorCollector()
  : Internal(new Internals)
{
  this->Internal->Callback->SetClientData(this->Internal);
  this->Internal->Callback->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* internal = static_cast<Internals*>(clientData);
      std::string message = callData ? static_cast<const char*>(callData) : "unknown error";
      // VTK prefixes "ERROR: In file, line N\nclass (address): "; keep what follows.
      const std::size_t colon = message.find("): ");
      if (colon != std::string::npos)
      {
        message = message.substr(colon + 3);
      }
      while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
      {
        message.pop_back();
      }
      internal->Messages.push_back(message);
    });
}

ErrorCollector::~ErrorCollector()
{
  delete this->Internal;
}

void ErrorCollector::Watch(vtkAlgorithm* algorithm)
{
  algorithm->AddObserver(vtkCommand::ErrorEvent, this->Internal->Callback);
  algorithm->AddObserver(vtkCommand::WarningEvent, this->Internal->Callback);
}

void ErrorCollector::ThrowIfError(const std::string& context) const
{
  if (!this->Internal->Messages.empty())
  {
    throw UsageError(context + this->Internal->Messages.front());
  }
}

void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& context)
{
  ErrorCollector errors;
  errors.Watch(algorithm);
  algorithm->Update();
  errors.ThrowIfError(context);
}

} // namespace cli
} // namespace globalcube
