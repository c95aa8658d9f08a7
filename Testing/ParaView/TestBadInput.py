"""Bad input through ParaView gives one clear error and no output.

In pvpython with the plugin loaded, the Global Cube Radiosity proxy on a bad image read from a .vti
file (a NaN Source, a missing Opacity array, an Opacity of 1.5) and with bad properties (a
FrameBufferSize of 0, which the property's range domain does not stop from Python, and a
MemoryLimit the run exceeds) must, on UpdatePipeline,

* report exactly one error from vtkGlobalCubeRadiosity naming what is wrong (the same texts as
  the C++ and Python tests), and no other error than the notice that VTK's executive gives after
  every failed RequestData ("Algorithm ... returned failure for request"), and no warning;
* leave the proxy's outputs empty (0 points and no arrays in the image, 0 cells in the hierarchy,
  0 rows in the convergence table), as ParaView's data information reports them.

One proxy runs a good file, then the bad cases one after the other, a good file between each: a
bad case after a good run must not show the good run's result, and a good run after a bad case
must give the result again. The test watches vtkOutputWindow's ErrorEvent and WarningEvent, which
is where ParaView's messages go (error_reports.py in Testing/Python).

    PYTHONPATH=Testing/Python pvpython --force-offscreen-rendering TestBadInput.py PLUGIN.so TMPDIR
"""
import math
import os
import sys

import paraview.simple as pv
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from error_reports import Reports  # Testing/Python, on PYTHONPATH
from haze_image import N, haze_image


def write_image(path, change=None):
    """Write an N^3 .vti with one emitting voxel in a grey haze (Source, Opacity, Albedo point
    arrays) after `change(point_data)`; returns the path."""
    image = haze_image()
    if change:
        change(image.GetPointData())
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    if not writer.Write():
        sys.exit(f"could not write {path}")
    return path


def output_contents(radiosity):
    """What ParaView's data information says the three outputs hold."""
    image = radiosity.GetDataInformation(0)
    return {
        "points": image.GetNumberOfPoints(),
        "point arrays": len(radiosity.PointData.keys()),
        "cell arrays": len(radiosity.CellData.keys()),
        "hierarchy cells": radiosity.GetDataInformation(1).GetNumberOfCells(),
        "convergence rows": radiosity.GetDataInformation(2).DataInformation.GetNumberOfRows(),
    }


def check_bad(label, radiosity, expected, reports):
    """The failures (strings) of one bad run: one clear error, nothing else, empty outputs."""
    radiosity.UpdatePipeline()
    failures = reports.check_one_clear_error([expected])
    contents = output_contents(radiosity)
    if any(contents.values()):
        failures.append(f"the outputs are not empty: {contents}")
    return [f"{label}: {failure}" for failure in failures]


def check_good(label, radiosity, reports):
    """The failures of a run that must succeed quietly with the result arrays."""
    radiosity.UpdatePipeline()
    failures = reports.check_quiet()
    if radiosity.GetDataInformation(0).GetNumberOfPoints() != N**3 or \
            "IncidentRadiation" not in radiosity.PointData.keys():
        failures.append(f"the output lacks the result: {output_contents(radiosity)}")
    return [f"{label}: {failure}" for failure in failures]


def main():
    plugin, directory = sys.argv[1], sys.argv[2]
    os.makedirs(directory, exist_ok=True)
    good = write_image(os.path.join(directory, "good.vti"))
    # (what is wrong, the file, the proxy's properties, the text the one error must contain)
    bad_cases = [
        ("NaN Source",
         write_image(os.path.join(directory, "nan-source.vti"),
                     lambda data: data.GetArray("Source").SetValue(5, math.nan)), {},
         "Source array 'Source' component 0 has value nan at voxel 5 (i, j, k) = (1, 1, 0): "
         "must be finite, >= 0 and at most 1e30"),
        ("missing Opacity",
         write_image(os.path.join(directory, "no-opacity.vti"),
                     lambda data: data.RemoveArray("Opacity")), {},
         "the input has no Opacity array selected (point arrays: 'Source', 'Albedo'; "
         "cell arrays: none)"),
        ("Opacity 1.5",
         write_image(os.path.join(directory, "opacity-1.5.vti"),
                     lambda data: data.GetArray("Opacity").SetValue(3, 1.5)), {},
         "Opacity array 'Opacity' component 0 has value 1.5 at voxel 3 (i, j, k) = (3, 0, 0): "
         "must be in [0, 1]"),
        ("FrameBufferSize 0", good, {"FrameBufferSize": 0},
         "FrameBufferSize 0 must be between 1 and 1024"),
        ("MemoryLimit exceeded", good, {"MemoryLimit": 1e-6},
         "the run needs an estimated "),
    ]

    pv.LoadPlugin(plugin)
    reports = Reports()
    reader = pv.XMLImageDataReader(FileName=[good])
    radiosity = pv.GlobalCubeRadiosity(Input=reader)
    radiosity.FrameBufferSize = 2
    radiosity.Backend = "CPU"

    failures = check_good("first good run", radiosity, reports)
    for label, path, properties, expected in bad_cases:
        good_values = {name: getattr(radiosity, name) for name in properties}
        reader.FileName = [path]
        for name, value in properties.items():
            setattr(radiosity, name, value)
        failures += check_bad(f"{label} after a good run", radiosity, expected, reports)
        reader.FileName = [good]
        for name, value in good_values.items():
            setattr(radiosity, name, value)
        failures += check_good(f"good run after {label}", radiosity, reports)

    if failures:
        print("\n".join(failures))
        sys.exit(f"{len(failures)} failures")
    print(f"bad input OK: {len(bad_cases)} bad cases in ParaView each gave one clear error and "
          "empty outputs, and a good run after each gave the result again")


if __name__ == "__main__":
    main()
