#!/usr/bin/python3
"""Write a colour-mapped PNG of the middle z-slice of a per-voxel array of a .vti file.

    /usr/bin/python3 scripts/slice_picture.py RESULT.vti ARRAY OUT.png

Needs no OpenGL context: the slice is mapped through a lookup table and written directly.
Values are shown on a logarithmic scale over four decades below the slice's maximum."""
import math
import sys

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkImagingCore import vtkExtractVOI, vtkImageMagnify, vtkImageMapToColors
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataReader


def main(path, array, png):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetPointData().GetArray(array) is None:
        sys.exit(f"slice_picture: {path} has no point array {array}")
    nx, ny, nz = image.GetDimensions()
    image.GetPointData().SetActiveScalars(array)
    voi = vtkExtractVOI()
    voi.SetInputData(image)
    voi.SetVOI(0, nx - 1, 0, ny - 1, nz // 2, nz // 2)
    voi.Update()
    top = voi.GetOutput().GetPointData().GetArray(array).GetRange(0)[1]
    if not top > 0:
        sys.exit(f"slice_picture: {array} is zero on the slice")
    table = vtkLookupTable()
    table.SetScaleToLog10()
    table.SetTableRange(top * 1e-4, top)
    table.SetHueRange(0.667, 0.0)
    table.SetBelowRangeColor(0, 0, 0, 1)
    table.UseBelowRangeColorOn()
    table.Build()
    colours = vtkImageMapToColors()
    colours.SetInputConnection(voi.GetOutputPort())
    colours.SetLookupTable(table)
    colours.SetOutputFormatToRGB()
    magnify = vtkImageMagnify()
    magnify.SetInputConnection(colours.GetOutputPort())
    factor = max(1, math.ceil(512 / max(nx, ny)))
    magnify.SetMagnificationFactors(factor, factor, 1)
    magnify.InterpolateOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(magnify.GetOutputPort())
    writer.SetFileName(png)
    writer.Write()


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
