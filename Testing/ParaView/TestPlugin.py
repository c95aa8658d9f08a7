"""The ParaView plugin in pvpython: it loads, its source and filter build the haze-block scene and
its radiosity, and the arrays equal a VTK-level run of the same settings (the wrapped Python
package, in the same process).

    pvpython TestPlugin.py PLUGIN.so
"""
import sys

import paraview.simple as pv
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

# LoadPlugin adds the plugin's proxies to the namespace it is given.
pv.LoadPlugin(sys.argv[1], ns=globals())

scene = GlobalCubeScene(  # noqa: F821 (defined by LoadPlugin)
    SceneName="haze-block", Size=8)
scene.UpdatePipeline()
radiosity = GlobalCubeRadiosity(Input=scene)  # noqa: F821
radiosity.SourceArray = ["POINTS", "Source"]
radiosity.OpacityArray = ["POINTS", "Opacity"]
radiosity.AlbedoArray = ["POINTS", "Albedo"]
radiosity.AnisotropyArray = ["POINTS", "(none)"]
radiosity.FrameBufferSize = 4
radiosity.Backend = "CPU"
radiosity.UpdatePipeline()
result = servermanager.Fetch(radiosity)
for name in ("Radiosity", "RadiosityFaces", "IncidentRadiation", "AbsorbedPower"):
    if result.GetPointData().GetArray(name) is None:
        sys.exit(f"the filter's output lacks {name}")
if result.GetFieldData().GetAbstractArray("Backend").GetValue(0) != "CPU":
    sys.exit("the run summary is missing from the field data")

# The same settings at the VTK level.
from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene  # noqa: E402

vtk_scene = vtkGlobalCubeScene()
vtk_scene.SetSceneName("haze-block")
vtk_scene.SetSize(8)
vtk_radiosity = vtkGlobalCubeRadiosity()
vtk_radiosity.SetInputConnection(vtk_scene.GetOutputPort())
vtk_radiosity.SetFrameBufferSize(4)
vtk_radiosity.SetBackendToCPU()
vtk_radiosity.Update()
expected = vtk_to_numpy(vtk_radiosity.GetOutput().GetPointData().GetArray("IncidentRadiation"))
got = vtk_to_numpy(result.GetPointData().GetArray("IncidentRadiation"))
if expected.shape != got.shape or abs(expected - got).max() > 1e-6 * abs(expected).max():
    sys.exit(f"ParaView and VTK runs differ: max |difference| {abs(expected - got).max()}")
print(f"plugin OK: G in [{got.min():.4g}, {got.max():.4g}], equal to the VTK-level run")
