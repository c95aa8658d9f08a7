// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ErrorCollector.h
 * The errors and warnings that VTK algorithms report during a run, collected so that the command
 * line reports the first as its one error line (VTK's output window is off).
 */
#ifndef globalcube_ErrorCollector_h
#define globalcube_ErrorCollector_h

#include <string>

class vtkAlgorithm;

namespace globalcube
{
namespace cli
{

class ErrorCollector
{
public:
  ErrorCollector();
  ~ErrorCollector();
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;

  /// Collect the errors and warnings of @p algorithm.
  void Watch(vtkAlgorithm* algorithm);
  /// Throw UsageError with @p context and the first message, if there was one.
  void ThrowIfError(const std::string& context) const;

private:
  struct Internals;
  Internals* Internal;
};

/// Update @p algorithm; the first error or warning it reports is thrown as UsageError after
/// @p context.
void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& context);

} // namespace cli
} // namespace globalcube

#endif
