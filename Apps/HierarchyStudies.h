// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HierarchyStudies.h
 * `globalcube bench table1 | framebuffer | threshold`: the paper's studies of the hierarchy.
 */
#ifndef globalcube_HierarchyStudies_h
#define globalcube_HierarchyStudies_h

#include <map>
#include <string>

namespace globalcube
{
namespace cli
{
class Options;

/// The options the studies take (name -> takes a value).
const std::map<std::string, bool>& HierarchyStudyOptions();
int BenchTable1(const Options& options);
int BenchFrameBuffer(const Options& options);
int BenchThreshold(const Options& options);

} // namespace cli
} // namespace globalcube

#endif
