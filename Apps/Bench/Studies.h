// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Studies.h
 * The studies of `globalcube-bench`, each a subcommand added with its options (Study.h says how
 * a study runs):
 * - `flat`, `backends` (SweepStudies.cxx): the rate of the flat sweep on the CPU and on OpenGL;
 * - `table1`, `framebuffer`, `threshold` (HierarchyStudies.cxx): the paper's studies of the
 *   hierarchy;
 * - `albedo` (AlbedoStudy.cxx): the acceleration at high albedo;
 * - `accuracy` (AccuracyStudy.cxx): every setting that trades accuracy for time, against a
 *   reference;
 * - `effects` (EffectsStudy.cxx): each shortcut of the effects analysis against the full model;
 * - `montecarlo` (MonteCarloStudy.cxx): the global cube against the Monte Carlo walk, in error
 *   and time;
 * - `mpi` (MpiStudy.cxx): strong scaling of the run divided among MPI ranks;
 * - `scale` (ScaleStudy.cxx): the single-level and the multi-level gather as the grid grows.
 */
#ifndef globalcube_bench_Studies_h
#define globalcube_bench_Studies_h

#include <vtk_cli11.h>

namespace globalcube
{
namespace bench
{

void AddSweepStudies(CLI::App& program);
void AddHierarchyStudies(CLI::App& program);
void AddAlbedoStudy(CLI::App& program);
void AddAccuracyStudy(CLI::App& program);
void AddEffectsStudy(CLI::App& program);
void AddMonteCarloStudy(CLI::App& program);
void AddMpiStudy(CLI::App& program);
void AddScaleStudy(CLI::App& program);

} // namespace bench
} // namespace globalcube

#endif
