// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CommandLine.h
 * Shared pieces of the globalcube command: option parsing, reading and writing .vti files with one
 * clear line per error, the progress bar and the JSON run summary.
 */
#ifndef globalcube_CommandLine_h
#define globalcube_CommandLine_h

#include "Settings.h"

#include <vtkSmartPointer.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkImageData;
class vtkMultiBlockDataSet;
class vtkRenderWindow;
class vtkTable;

namespace globalcube
{
namespace cli
{

/// A user error: printed as one line, exit status 1.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// `--name value` options and positional arguments of one subcommand.
class Options
{
public:
  /// Parse @p args; every option must be in @p known (name -> takes a value).
  Options(const std::vector<std::string>& args, const std::map<std::string, bool>& known);

  const std::vector<std::string>& Positional() const { return this->PositionalArguments; }
  bool Has(const std::string& name) const { return this->Values.count(name) != 0; }
  std::string String(const std::string& name, const std::string& fallback = std::string()) const;
  double Number(const std::string& name, double fallback) const;
  long long Integer(const std::string& name, long long fallback) const;
  /// The choice (Settings.h) named by option @p name, @p fallback where it is absent; a name that
  /// is no choice throws UsageError listing the choices.
  template <typename Choice>
  Choice Choose(const std::string& name, Choice fallback) const
  {
    if (!this->Has(name))
    {
      return fallback;
    }
    const std::string text = this->String(name);
    Choice choice = fallback;
    if (!ParseChoice(text, choice))
    {
      throw UsageError(
        name + " must be " + ListChoiceTokens<Choice>() + ", not '" + text + "'");
    }
    return choice;
  }

private:
  std::map<std::string, std::string> Values;
  std::vector<std::string> PositionalArguments;
};

/// Collects the VTK errors of a run so that they can be reported as one line.
class ErrorCollector
{
public:
  ErrorCollector();
  ~ErrorCollector();
  void Watch(vtkAlgorithm* algorithm);
  /// Throw UsageError with the first error message if there was one.
  void ThrowIfError(const std::string& context) const;

private:
  struct Internals;
  Internals* Internal;
};

/// Read a .vti file; a missing, unreadable, truncated or non-VTI file throws UsageError.
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path);
/// Write @p data to @p path through a temporary file, so that a failed run leaves no file behind.
void WriteImage(vtkImageData* image, const std::string& path);

/// Write the blocks of @p hierarchy to @p path (.vtm, its pieces in a folder beside it).
void WriteMultiBlock(vtkMultiBlockDataSet* hierarchy, const std::string& path);
/// The columns of @p table as CSV, a header row first.
std::string TableCsv(vtkTable* table);

/// Write what @p window shows to @p path as PNG (throws std::runtime_error).
void WritePng(vtkRenderWindow* window, const std::string& path);

/// Show a progress bar on stderr for runs of more than a second.
void AttachProgressBar(vtkAlgorithm* algorithm, const std::string& label);

/// The field data summary (and the convergence table, if given) as a JSON object.
std::string SummaryJson(vtkDataObject* data, vtkTable* convergence);
void WriteText(const std::string& path, const std::string& text);

/// Peak resident memory of this process, in MiB.
double PeakMemoryMiB();

} // namespace cli
} // namespace globalcube

#endif
