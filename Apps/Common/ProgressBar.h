// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ProgressBar.h
 * A progress bar on stderr for the runs of an algorithm that take more than a second.
 */
#ifndef globalcube_ProgressBar_h
#define globalcube_ProgressBar_h

#include <string>

class vtkAlgorithm;

namespace globalcube
{
namespace cli
{

/// Show @p algorithm's progress as "LABEL [####....]  42% 3.1 s", and its time when it ends.
void AttachProgressBar(vtkAlgorithm* algorithm, const std::string& label);

} // namespace cli
} // namespace globalcube

#endif
