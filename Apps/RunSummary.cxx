// SPDX-License-Identifier: BSD-3-Clause
#include "RunSummary.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <vtk_nlohmannjson.h>
#include VTK_NLOHMANN_JSON(json.hpp)

#include <cmath>

namespace globalcube
{
namespace cli
{
namespace
{
/// The keys in the order of the field data and of the table's columns.
using Json = nlohmann::ordered_json;

/**
 * @p value as a JSON number. The summary keeps counts in double arrays: an integral value is
 * written as an integer (FrameBufferSize 4, not 4.0).
 */
Json Number(double value)
{
  if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 9e15)
  {
    return static_cast<long long>(value);
  }
  return value; // nlohmann writes a non-finite number as null
}
} // namespace

std::string SummaryJson(vtkDataObject* data, vtkTable* convergence)
{
  Json summary = Json::object();
  vtkFieldData* fields = data->GetFieldData();
  for (int i = 0; i < fields->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(i);
    Json& value = summary[array->GetName()];
    if (auto* strings = vtkStringArray::SafeDownCast(array))
    {
      value = strings->GetNumberOfValues() ? strings->GetValue(0) : std::string();
    }
    else if (auto* numbers = vtkDataArray::SafeDownCast(array))
    {
      const int components = numbers->GetNumberOfComponents();
      if (components == 1)
      {
        value = Number(numbers->GetComponent(0, 0));
      }
      else
      {
        value = Json::array();
        for (int c = 0; c < components; ++c)
        {
          value.push_back(Number(numbers->GetComponent(0, c)));
        }
      }
    }
  }
  if (convergence)
  {
    Json& steps = summary["Convergence"] = Json::array();
    for (vtkIdType row = 0; row < convergence->GetNumberOfRows(); ++row)
    {
      Json step = Json::object();
      for (vtkIdType column = 0; column < convergence->GetNumberOfColumns(); ++column)
      {
        const vtkVariant value = convergence->GetValue(row, column);
        step[convergence->GetColumnName(column)] =
          value.IsString() ? Json(value.ToString()) : Number(value.ToDouble());
      }
      steps.push_back(step);
    }
  }
  // A name or a message that is not valid UTF-8 is written with replacement characters.
  return summary.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

} // namespace cli
} // namespace globalcube
