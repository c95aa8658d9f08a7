#!/usr/bin/python3
"""Build a scene with numpy, compute its radiosity with globalcube, and save a picture.

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 examples/numpy_scene.py OUT_DIR

The scene (24^3 voxels of 1 cm): a glowing ball in thin scattering haze, a white opaque floor,
and a red block; the picture is the middle slice of IncidentRadiation on a log scale, rendered on
globalcube's headless window (no X server needed). Prints the run summary; exits non-zero when
the result is not what the physics says (light everywhere, none inside the block).
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkImageSlice, vtkImageSliceMapper, vtkRenderer,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL implementations of the mappers)

from globalcube import vtkGlobalCubeOffscreenWindow, vtkGlobalCubeRadiosity

N = 24


def make_scene():
    """Source, Opacity (per voxel) and Albedo on an N^3 grid, as a vtkImageData."""
    z, y, x = np.mgrid[0:N, 0:N, 0:N].astype(np.float32) + 0.5  # voxel centres, k-j-i order
    source = np.zeros((N, N, N), np.float32)
    opacity = np.full((N, N, N), 0.05, np.float32)  # haze: 5% of the light removed per voxel
    albedo = np.full((N, N, N), 0.8, np.float32)
    ball = (x - 7) ** 2 + (y - 16) ** 2 + (z - 12) ** 2 < 3.0 ** 2
    source[ball] = 10.0
    opacity[ball] = 0.9
    albedo[ball] = 0.0
    floor = y < 2
    opacity[floor] = 1.0
    albedo[floor] = 0.9
    block = (x > 14) & (x < 20) & (y >= 2) & (y < 10) & (z > 8) & (z < 16)
    opacity[block] = 1.0
    albedo[block] = 0.5

    image = vtkImageData()
    image.SetDimensions(N, N, N)  # one point per voxel: point data
    image.SetSpacing(0.01, 0.01, 0.01)
    for name, values in (("Source", source), ("Opacity", opacity), ("Albedo", albedo)):
        array = numpy_to_vtk(values.ravel(), deep=True)
        array.SetName(name)
        image.GetPointData().AddArray(array)
    return image, floor | block


def save_slice(image, array, path):
    """The middle z slice of `array`, log scale over four decades, rendered headless."""
    image.GetPointData().SetActiveScalars(array)
    top = image.GetPointData().GetArray(array).GetRange()[1]
    colours = vtkLookupTable()
    colours.SetScaleToLog10()
    colours.SetTableRange(top * 1e-4, top)
    colours.SetHueRange(0.667, 0.0)
    colours.Build()
    mapper = vtkImageSliceMapper()
    mapper.SetInputData(image)
    mapper.SetOrientationToZ()
    mapper.SetSliceNumber(N // 2)
    slice_prop = vtkImageSlice()
    slice_prop.SetMapper(mapper)
    slice_prop.GetProperty().SetLookupTable(colours)
    slice_prop.GetProperty().UseLookupTableScalarRangeOn()
    slice_prop.GetProperty().SetInterpolationTypeToNearest()
    renderer = vtkRenderer()
    renderer.AddViewProp(slice_prop)
    renderer.GetActiveCamera().ParallelProjectionOn()
    renderer.ResetCamera()
    window = vtkGlobalCubeOffscreenWindow()
    window.SetDevice(vtkGlobalCubeOffscreenWindow.SOFTWARE)
    window.SetSize(400, 400)
    if not window.InitializeContext():
        sys.exit("no headless OpenGL context: " + window.GetContextError())
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    image, opaque = make_scene()
    radiosity = vtkGlobalCubeRadiosity()
    radiosity.SetInputData(image)
    radiosity.SetFrameBufferSize(8)
    radiosity.Update()
    result = radiosity.GetOutput()
    fields = result.GetFieldData()
    for name in ("Backend", "Device", "Effects"):
        print(f"{name}: {fields.GetAbstractArray(name).GetValue(0)}")
    for name in ("Iterations", "Residual", "TotalEmittedPower", "TotalAbsorbedPower",
                 "TotalEscapedPower"):
        print(f"{name}: {fields.GetArray(name).GetValue(0):.6g}")

    g = vtk_to_numpy(result.GetPointData().GetArray("IncidentRadiation")).reshape(N, N, N)
    if not np.all(np.isfinite(g)) or g.min() < 0:
        sys.exit("IncidentRadiation is not finite and non-negative")
    haze = ~opaque
    if not np.all(g[haze] > 0):
        sys.exit("some haze voxel receives no light")
    interior = g[10:14, 4:8, 16:18]  # inside the opaque block, away from its surface
    print(f"G: ball {g[12, 16, 7]:.4g}, haze mean {g[haze].mean():.4g}, "
          f"block interior {interior.max():.3g}")
    if interior.max() != 0:
        sys.exit("light inside the opaque block")
    save_slice(result, "IncidentRadiation", os.path.join(out_dir, "numpy_scene_G.png"))
    print("wrote", os.path.join(out_dir, "numpy_scene_G.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
