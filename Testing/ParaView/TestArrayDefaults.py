"""The filter's array selections default to the arrays named Source, Opacity, Albedo and
Anisotropy, in pvpython whether or not the input has run when the filter is created: on a reader
of point data and of an input without Albedo (both ways), of cell data (after it has run: before,
the selection can only say point data, and ParaView interpolates cell data to points for it), and
on the scene source. Every Apply with all defaults succeeds and gives the VTK-level filter's
answer with its defaults.

    pvpython TestArrayDefaults.py PLUGIN.so WORK_DIR
"""
import os
import sys

import paraview.simple as pv
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene

pv.LoadPlugin(sys.argv[1])
work = sys.argv[2]
os.makedirs(work, exist_ok=True)


def scene(name, size):
    source = vtkGlobalCubeScene()
    source.SetSceneName(name)
    source.SetSize(size)
    source.Update()
    return source.GetOutput()


def as_cells(points):
    """The same voxels as cell data of an image one point larger."""
    cells = vtkImageData()
    cells.SetDimensions(*[n + 1 for n in points.GetDimensions()])
    cells.SetSpacing(points.GetSpacing())
    cells.SetOrigin(*[o - 0.5 * h for o, h in zip(points.GetOrigin(), points.GetSpacing())])
    for i in range(points.GetPointData().GetNumberOfArrays()):
        cells.GetCellData().AddArray(points.GetPointData().GetArray(i))
    return cells


def write(image, name):
    path = os.path.join(work, name + ".vti")
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()
    return path


def vtk_answer(image):
    """IncidentRadiation of the VTK-level filter with its defaults (FrameBufferSize 2)."""
    radiosity = vtkGlobalCubeRadiosity()
    radiosity.SetInputData(image)
    radiosity.SetFrameBufferSize(2)
    radiosity.Update()
    output = radiosity.GetOutput()
    where = output.GetPointData() if output.GetPointData().GetArray("Source") else output.GetCellData()
    return vtk_to_numpy(where.GetArray("IncidentRadiation"))


lounge = scene("lounge", 8)
no_albedo = scene("isothermal-cube", 6)
no_albedo.GetPointData().RemoveArray("Albedo")
inputs = {
    "lounge points": (write(lounge, "lounge-points"), lounge, "Albedo", (False, True)),
    "lounge cells": (write(as_cells(lounge), "lounge-cells"), as_cells(lounge), "Albedo", (True,)),
    "no albedo": (write(no_albedo, "no-albedo"), no_albedo, "(none)", (False, True)),
}
problems = []
for label, (path, image, albedo, updates) in inputs.items():
    expected = vtk_answer(image)
    for updated in updates:
        reader = pv.XMLImageDataReader(FileName=[path])
        if updated:
            reader.UpdatePipeline()
        radiosity = pv.GlobalCubeRadiosity(Input=reader)
        chosen = [radiosity.SourceArray[1], radiosity.OpacityArray[1], radiosity.AlbedoArray[1],
                  radiosity.AnisotropyArray[1]]
        # Before the input has run the names wait to be resolved; after, absent optional ones are
        # (none).
        wanted = ["Source", "Opacity", albedo if updated else "Albedo",
                  "(none)" if updated else "Anisotropy"]
        if chosen != wanted:
            problems.append(f"{label}, {'updated' if updated else 'not updated'}: {chosen}, not {wanted}")
        radiosity.FrameBufferSize = 2
        radiosity.UpdatePipeline()
        result = servermanager.Fetch(radiosity)
        where = result.GetPointData() if result.GetPointData().GetArray("Source") else result.GetCellData()
        got = where.GetArray("IncidentRadiation")
        if got is None:
            problems.append(f"{label}, {'updated' if updated else 'not updated'}: Apply with defaults failed")
        elif abs(vtk_to_numpy(got) - expected).max() > 1e-6 * abs(expected).max():
            problems.append(f"{label}: the answer differs from the VTK-level filter's")
        pv.Delete(radiosity)
        pv.Delete(reader)

# The scene source, never updated before the filter is made.
source = pv.GlobalCubeScene(SceneName="lounge", Size=8)
radiosity = pv.GlobalCubeRadiosity(Input=source)
radiosity.FrameBufferSize = 2
radiosity.UpdatePipeline()
got = servermanager.Fetch(radiosity).GetPointData().GetArray("IncidentRadiation")
if got is None or abs(vtk_to_numpy(got) - vtk_answer(lounge)).max() > 1e-6 * vtk_answer(lounge).max():
    problems.append("the scene source with defaults does not give the VTK-level answer")

for problem in problems:
    print("problem:", problem)
if problems:
    sys.exit(1)
print("array defaults OK")
