"""The ParaView plugin in pvpython: it loads, its source and filter build the lounge scene and its
hierarchical radiosity, the hierarchy output has its levels, and the arrays equal a VTK-level run
of the same settings (the wrapped Python package, in the same process).

    pvpython TestPlugin.py PLUGIN.so
"""
import sys

from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

from lounge_pipeline import lounge_radiosity

radiosity = lounge_radiosity(sys.argv[1], size=12, levels=2)
radiosity.UpdatePipeline()
hierarchy = servermanager.Fetch(radiosity, idx=1)
names = [hierarchy.GetMetaData(m).Get(hierarchy.NAME()) for m in range(hierarchy.GetNumberOfBlocks())]
if names != ["Level 0", "Level 1", "Level 2"]:
    sys.exit(f"the hierarchy output has blocks {names}")
for m in range(3):
    for array in ("IsLeaf", "RefinedBy", "Radiosity"):
        if hierarchy.GetBlock(m).GetCellData().GetArray(array) is None:
            sys.exit(f"the hierarchy's Level {m} lacks {array}")
result = servermanager.Fetch(radiosity)
for name in ("Radiosity", "RadiosityFaces", "IncidentRadiation", "AbsorbedPower"):
    if result.GetPointData().GetArray(name) is None:
        sys.exit(f"the filter's output lacks {name}")
if result.GetFieldData().GetAbstractArray("Backend").GetValue(0) != "CPU":
    sys.exit("the run summary is missing from the field data")
effects = result.GetFieldData().GetAbstractArray("Effects").GetValue(0)
if "RGB (3 channels differ)" not in effects or "hierarchy of 2 levels" not in effects:
    sys.exit(f"the field data's Effects does not describe the lounge's run: {effects}")

# An accuracy preset from the GUI's property, recorded in the field data.
radiosity.Accuracy = "Draft"
radiosity.UpdatePipeline()
draft = servermanager.Fetch(radiosity)
if draft.GetFieldData().GetAbstractArray("Accuracy").GetValue(0) != "draft" or \
        draft.GetFieldData().GetArray("FrameBufferSize").GetValue(0) != 4:
    sys.exit("the Draft preset is not what the run used")
radiosity.Accuracy = "Custom"

# The same settings at the VTK level.
from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene  # noqa: E402

vtk_scene = vtkGlobalCubeScene()
vtk_scene.SetSceneName("lounge")
vtk_scene.SetSize(12)
vtk_radiosity = vtkGlobalCubeRadiosity()
vtk_radiosity.SetInputConnection(vtk_scene.GetOutputPort())
vtk_radiosity.SetFrameBufferSize(4)
vtk_radiosity.SetHierarchyLevels(2)
vtk_radiosity.SetBackendToCPU()
vtk_radiosity.Update()
expected = vtk_to_numpy(vtk_radiosity.GetOutput().GetPointData().GetArray("IncidentRadiation"))
got = vtk_to_numpy(result.GetPointData().GetArray("IncidentRadiation"))
if expected.shape != got.shape or abs(expected - got).max() > 1e-6 * abs(expected).max():
    sys.exit(f"ParaView and VTK runs differ: max |difference| {abs(expected - got).max()}")
print(f"plugin OK: lounge, hierarchy of {names}, G in [{got.min():.4g}, {got.max():.4g}], equal to the VTK-level run")
