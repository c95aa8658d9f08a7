// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Study.h
 * A study of `globalcube-bench`, in three parts: the plan (the settings to measure, all checked
 * before the first is measured), the runner (measures each setting into rows of the study's table,
 * printing each row as it is measured), and the report (the table written as CSV by
 * vtkDelimitedTextWriter, and a plot). RunStudy() runs one.
 */
#ifndef globalcube_bench_Study_h
#define globalcube_bench_Study_h

#include "CommandLine.h"
#include "Plot.h"

#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkVariant.h>
#include <vtk_cli11.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace globalcube
{
namespace bench
{
using cli::Plot;
using cli::PlotSeries;

/// A column of a study's table: its name (the CSV's header) and its value in a row (an invalid
/// vtkVariant where the row has none).
template <typename Row>
struct Column
{
  std::string Name;
  std::function<vtkVariant(const Row&)> Value;
};

/**
 * What a study plans, measures and reports, from the @p OptionsType it was given. @p Setting is
 * what the plan lists, @p Row a row of the table; a setting may give several rows (a solve's
 * relaxation steps, a backend each).
 */
template <typename OptionsType, typename Setting, typename Row>
class Study
{
public:
  explicit Study(const OptionsType& options)
    : Options(options)
  {
  }
  virtual ~Study() = default;
  /// The settings to measure, in order; a bad option or an unusable device throws here.
  virtual std::vector<Setting> Plan() = 0;
  /// What the run measures, printed before the first row (after Plan).
  virtual std::string Describe() const = 0;
  /// Measure @p setting and append its rows to @p rows (the rows measured so far).
  virtual void Measure(const Setting& setting, std::vector<Row>& rows) = 0;
  /// What needs every row (the accuracy study's Pareto fronts), after the last is measured.
  virtual void Conclude(std::vector<Row>& rows) { static_cast<void>(rows); }
  /// The table's columns, in order.
  virtual std::vector<Column<Row>> Columns() const = 0;
  /// The plot of the measured rows.
  virtual Plot Draw(const std::vector<Row>& rows) const = 0;

protected:
  const OptionsType Options;
};

/// Where a study's report goes: the table (CSV) and the plot (PNG).
struct ReportFiles
{
  std::string Csv;
  std::string Plot;
};

/// --csv and --plot into @p files, by default @p study.csv and @p study.png.
void AddReportOptions(CLI::App& command, const std::string& study, ReportFiles& files);

/// Prints a table on stdout a row at a time, each column as wide as its name or 10 characters.
class TablePrinter
{
public:
  /// Print @p description and the header of @p names.
  TablePrinter(const std::string& description, const std::vector<std::string>& names);
  void Print(const std::vector<vtkVariant>& values) const;

private:
  std::vector<std::size_t> Widths;
};

/**
 * The table of @p values (a row each) under the column @p names: a column whose values are all
 * whole numbers is a vtkTypeInt64Array, all numbers a vtkDoubleArray, no numbers a
 * vtkStringArray, else a vtkVariantArray; an invalid value is an empty string.
 */
vtkSmartPointer<vtkTable> MakeTable(
  const std::vector<std::string>& names, const std::vector<std::vector<vtkVariant>>& values);

/// Write @p table to files.Csv and @p plot to files.Plot, and say so.
void WriteReport(const ReportFiles& files, vtkTable* table, const Plot& plot);

/// Plan, measure and report @p study (its rows printed as they are measured).
template <typename OptionsType, typename Setting, typename Row>
void RunStudy(Study<OptionsType, Setting, Row>& study, const ReportFiles& files)
{
  const std::vector<Setting> plan = study.Plan();
  const std::vector<Column<Row>> columns = study.Columns();
  std::vector<std::string> names;
  for (const Column<Row>& column : columns)
  {
    names.push_back(column.Name);
  }
  const auto valuesOf = [&columns](const Row& row)
  {
    std::vector<vtkVariant> values;
    for (const Column<Row>& column : columns)
    {
      values.push_back(column.Value(row));
    }
    return values;
  };
  const TablePrinter printer(study.Describe(), names);
  std::vector<Row> rows;
  for (const Setting& setting : plan)
  {
    const std::size_t first = rows.size();
    study.Measure(setting, rows);
    for (std::size_t r = first; r < rows.size(); ++r)
    {
      printer.Print(valuesOf(rows[r]));
    }
  }
  study.Conclude(rows);
  std::vector<std::vector<vtkVariant>> values;
  for (const Row& row : rows)
  {
    values.push_back(valuesOf(row));
  }
  WriteReport(files, MakeTable(names, values), study.Draw(rows));
}

/**
 * Add the subcommand @p name to @p program: it runs a @p StudyType made from @p options (parsed
 * into by the options the caller adds), with --csv and --plot into @p report (a part of
 * @p options).
 */
template <typename StudyType, typename Options>
CLI::App* AddStudy(CLI::App& program, const std::string& name, const std::string& description,
  const std::shared_ptr<Options>& options, ReportFiles& report)
{
  CLI::App* command = cli::AddCommand(program, name, description,
    [options, &report]()
    {
      StudyType study(*options);
      RunStudy(study, report);
    });
  AddReportOptions(*command, name, report);
  return command;
}

} // namespace bench
} // namespace globalcube

#endif
