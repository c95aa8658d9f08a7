// SPDX-License-Identifier: BSD-3-Clause
#include "Study.h"

#include "CommandLine.h"
#include "Files.h"

#include <vtkDoubleArray.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTypeInt64Array.h>
#include <vtkVariantArray.h>

#include <algorithm>
#include <iostream>

namespace globalcube
{
namespace bench
{

void AddReportOptions(CLI::App& command, const std::string& study, ReportFiles& files)
{
  files = { study + ".csv", study + ".png" };
  cli::AddOption(command, "--csv", files.Csv, "the table")->type_name("OUT.csv");
  cli::AddOption(command, "--plot", files.Plot, "the plot")->type_name("OUT.png");
}

TablePrinter::TablePrinter(const std::string& description, const std::vector<std::string>& names)
{
  std::cout << description << "\n";
  for (const std::string& name : names)
  {
    this->Widths.push_back(std::max<std::size_t>(name.size(), 10));
    std::cout << (this->Widths.size() > 1 ? " " : "")
              << std::string(this->Widths.back() - name.size(), ' ') << name;
  }
  std::cout << std::endl;
}

void TablePrinter::Print(const std::vector<vtkVariant>& values) const
{
  for (std::size_t c = 0; c < values.size(); ++c)
  {
    const std::string text = values[c].IsValid() ? values[c].ToString() : "";
    std::cout << (c ? " " : "")
              << std::string(this->Widths[c] - std::min(text.size(), this->Widths[c]), ' ') << text;
  }
  std::cout << std::endl;
}

namespace
{
bool IsWholeNumber(const vtkVariant& value)
{
  return value.IsNumeric() && !value.IsFloat() && !value.IsDouble();
}
} // namespace

vtkSmartPointer<vtkTable> MakeTable(
  const std::vector<std::string>& names, const std::vector<std::vector<vtkVariant>>& values)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  for (std::size_t c = 0; c < names.size(); ++c)
  {
    const auto all = [&values, c](bool (*test)(const vtkVariant&))
    {
      return std::all_of(values.begin(), values.end(),
        [c, test](const std::vector<vtkVariant>& row) { return test(row[c]); });
    };
    vtkSmartPointer<vtkAbstractArray> column;
    if (all(&IsWholeNumber))
    {
      column = vtkSmartPointer<vtkTypeInt64Array>::New();
    }
    else if (all([](const vtkVariant& value) { return value.IsNumeric(); }))
    {
      column = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else if (all([](const vtkVariant& value) { return !value.IsNumeric(); }))
    {
      column = vtkSmartPointer<vtkStringArray>::New();
    }
    else
    {
      // Numbers with gaps or words among them: each value keeps its type (CSV: numbers bare).
      column = vtkSmartPointer<vtkVariantArray>::New();
    }
    column->SetName(names[c].c_str());
    column->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    for (std::size_t r = 0; r < values.size(); ++r)
    {
      const vtkVariant& value = values[r][c];
      column->SetVariantValue(static_cast<vtkIdType>(r), value.IsValid() ? value : vtkVariant(""));
    }
    table->AddColumn(column);
  }
  return table;
}

void WriteReport(const ReportFiles& files, vtkTable* table, const Plot& plot)
{
  cli::WriteCsv(table, files.Csv);
  plot.Write(files.Plot);
  std::cout << "wrote " << files.Csv << " and " << files.Plot << std::endl;
}

} // namespace bench
} // namespace globalcube
