// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Commands.h
 * The subcommands of `globalcube`, each added to the program with its options.
 */
#ifndef globalcube_Commands_h
#define globalcube_Commands_h

#include <vtk_cli11.h>

namespace globalcube
{
namespace cli
{

/// `scene NAME -o OUT.vti`: a procedural scene; `scenes`: the list of them.
void AddSceneCommands(CLI::App& program);
/// `solve IN.vti -o OUT.vti`: the global cube (vtkGlobalCubeRadiosity).
void AddSolveCommand(CLI::App& program);
/// `montecarlo IN.vti -o OUT.vti --histories N`: the Monte Carlo reference.
void AddMonteCarloCommand(CLI::App& program);
/// `picture IN.vti ARRAY -o OUT.png`: a slice or a volume rendering on the headless window.
void AddPictureCommand(CLI::App& program);

} // namespace cli
} // namespace globalcube

#endif
