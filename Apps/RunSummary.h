// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RunSummary.h
 * The run summary of `solve --json` and `montecarlo --json`: a JSON object of the output's field
 * data (vtkGlobalCubeSummary) and, for a solve, its convergence table.
 */
#ifndef globalcube_RunSummary_h
#define globalcube_RunSummary_h

#include <string>

class vtkDataObject;
class vtkTable;

namespace globalcube
{
namespace cli
{

/**
 * The field data of @p data as a JSON object, an array's name its key (a string, a number, or a
 * list of numbers for several components; non-finite numbers are null), and the rows of
 * @p convergence, if given, as the objects of its list "Convergence".
 */
std::string SummaryJson(vtkDataObject* data, vtkTable* convergence);

} // namespace cli
} // namespace globalcube

#endif
