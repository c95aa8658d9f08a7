"""Bad input through the Python interface gives one clear error and no output.

For every kind of bad input that the C++ test RadiosityFilter.BadInputGivesOneClearErrorAndNoOutput
covers (bad values, components, arrays, spacing and properties; properties are not clamped when
set, so a value out of range is bad input of the run), and a few more (RGB and integer arrays,
mixed point and cell data, a wrong tuple count, NaN properties), vtkGlobalCubeRadiosity run from
the wrapped `globalcube` package must

* report exactly one error of its own, and that error must name what is wrong: the array, the
  component, the value and the first bad voxel (index and i, j, k) where there is one (the same
  texts as the C++ test and the command line);
* report nothing else: no warning, and no other error than the notice that VTK's executive gives
  after every failed RequestData ("Algorithm ... returned failure for request");
* return from Update() with failure (0) instead of crashing or raising;
* leave all three outputs empty: no points and no arrays in the image, no hierarchy blocks and no
  convergence rows. This includes a filter that produced a good result just before, so that a
  caller never gets a stale result for a bad input.

The test watches vtkOutputWindow's ErrorEvent and WarningEvent (error_reports.py), so it sees
what a Python user sees.

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 Testing/Python/TestBadInput.py
"""
import math
import sys

import numpy as np
from vtkmodules.vtkCommonCore import vtkLogger
from vtkmodules.vtkCommonDataModel import vtkImageData

from error_reports import Reports
from haze_image import N, haze_image, point_array
from globalcube import vtkGlobalCubeRadiosity

def with_value(name, voxel, value, component=0):
    """A good image whose array `name` has `value` at (`voxel`, `component`)."""
    image = haze_image()
    image.GetPointData().GetArray(name).SetComponent(voxel, component, value)
    return image


def with_array(name, values, cells=False):
    """A good image whose array `name` is replaced by `values` (as cell data if `cells`)."""
    image = haze_image()
    image.GetPointData().RemoveArray(name)
    (image.GetCellData() if cells else image.GetPointData()).AddArray(point_array(name, values))
    return image


def without(name):
    """A good image without the array `name`."""
    image = haze_image()
    image.GetPointData().RemoveArray(name)
    return image


def with_spacing(*spacing):
    """A good image with this spacing."""
    image = haze_image()
    image.SetSpacing(*spacing)
    return image


def anisotropy(voxel, value):
    """A good image with an Anisotropy array of 0.5 but `value` at `voxel`."""
    g = np.full(N**3, 0.5, dtype=np.float32)
    g[voxel] = value
    image = haze_image()
    image.GetPointData().AddArray(point_array("Anisotropy", g))
    return image


def integers_with(voxel, value):
    """An int32 array of N^3 zeros but `value` at `voxel`."""
    values = np.zeros(N**3, dtype=np.int32)
    values[voxel] = value
    return values


def rgb_source(voxel, component, value):
    """A good image with an RGB Source of zeros but `value` at (`voxel`, `component`)."""
    rgb = np.zeros((N**3, 3), dtype=np.float32)
    rgb[voxel, component] = value
    return with_array("Source", rgb)


# (what is wrong, the image, the filter's settings, the texts the one error must contain)
BAD_CASES = [
    ("NaN Source", lambda: with_value("Source", 5, math.nan), {},
     ["Source array 'Source' component 0 has value nan at voxel 5 (i, j, k) = (1, 1, 0): "
      "must be finite, >= 0 and at most 1e30"]),
    ("Inf Source", lambda: with_value("Source", 63, math.inf), {},
     ["Source array 'Source' component 0 has value inf at voxel 63 (i, j, k) = (3, 3, 3): "
      "must be finite, >= 0 and at most 1e30"]),
    ("negative Source", lambda: with_value("Source", 2, -1.0), {},
     ["Source array 'Source' component 0 has value -1 at voxel 2 (i, j, k) = (2, 0, 0): "
      "must be finite, >= 0 and at most 1e30"]),
    ("Source too large for single-precision outputs", lambda: with_value("Source", 5, 1e31), {},
     ["Source array 'Source' component 0 has value 1e+31 at voxel 5 (i, j, k) = (1, 1, 0): "
      "must be finite, >= 0 and at most 1e30"]),
    ("negative integer Source", lambda: with_array("Source", integers_with(9, -3)), {},
     ["Source array 'Source' component 0 has value -3 at voxel 9 (i, j, k) = (1, 2, 0)"]),
    ("negative blue of an RGB Source", lambda: rgb_source(9, 2, -0.5), {},
     ["Source array 'Source' component 2 has value -0.5 at voxel 9 (i, j, k) = (1, 2, 0)"]),
    ("Opacity 1.5", lambda: with_value("Opacity", 3, 1.5), {},
     ["Opacity array 'Opacity' component 0 has value 1.5 at voxel 3 (i, j, k) = (3, 0, 0): "
      "must be in [0, 1]"]),
    ("NaN Opacity", lambda: with_value("Opacity", 10, math.nan), {},
     ["Opacity array 'Opacity' component 0 has value nan at voxel 10 (i, j, k) = (2, 2, 0): "
      "must be in [0, 1]"]),
    ("Albedo -0.1", lambda: with_value("Albedo", 20, -0.1), {},
     ["Albedo array 'Albedo' component 0 has value -0.1 at voxel 20 (i, j, k) = (0, 1, 1): "
      "must be in [0, 1]"]),
    ("Anisotropy 1", lambda: anisotropy(7, 1.0), {},
     ["Anisotropy array 'Anisotropy' component 0 has value 1 at voxel 7 (i, j, k) = (3, 1, 0): "
      "must be in (-1, 1)"]),
    ("Anisotropy -1", lambda: anisotropy(48, -1.0), {},
     ["Anisotropy array 'Anisotropy' component 0 has value -1 at voxel 48 (i, j, k) = (0, 0, 3)"]),
    ("2-component Source", lambda: with_array("Source", np.zeros((N**3, 2), np.float32)), {},
     ["Source array 'Source' has 2 components: 1 (gray) or 3 (RGB) are accepted"]),
    ("Opacity with 10 tuples", lambda: with_array("Opacity", np.full(10, 0.5, np.float32)), {},
     ["Opacity array 'Opacity' has 10 tuples for 64 voxels"]),
    ("Opacity as cell data",
     lambda: with_array("Opacity", np.full((N - 1)**3, 0.5, np.float32), cells=True), {},
     ["Opacity array 'Opacity' is cell data but Source is point data: "
      "all arrays must have the same association"]),
    ("missing Opacity", lambda: without("Opacity"), {},
     ["the input has no Opacity array selected (point arrays: 'Source', 'Albedo'; "
      "cell arrays: none)"]),
    ("missing Source", lambda: without("Source"), {},
     ["the input has no Source array selected (point arrays: 'Opacity', 'Albedo'; "
      "cell arrays: none)"]),
    ("empty image", vtkImageData, {}, ["the input image is empty"]),
    ("spacing 0", lambda: with_spacing(0.25, 0.0, 0.25), {},
     ["the image spacing (0.25, 0, 0.25) must be finite and > 0 along every axis"]),
    ("negative spacing", lambda: with_spacing(0.25, 0.25, -0.25), {},
     ["the image spacing (0.25, 0.25, -0.25) must be finite and > 0 along every axis"]),
    ("NaN spacing", lambda: with_spacing(math.nan, 0.25, 0.25), {},
     ["the image spacing (nan, 0.25, 0.25) must be finite and > 0 along every axis"]),
    # Properties out of range are not clamped when set: the run names the property, its value
    # and its range.
    ("FrameBufferSize 0", haze_image, {"FrameBufferSize": 0},
     ["FrameBufferSize 0 must be between 1 and 1024"]),
    ("FrameBufferSize 5000", haze_image, {"FrameBufferSize": 5000},
     ["FrameBufferSize 5000 must be between 1 and 1024"]),
    ("level FrameBufferSize 5000", haze_image,
     {"HierarchyLevels": 1, "LevelFrameBufferSize": (0, 5000)},
     ["the FrameBufferSize of level 0, 5000, must be at most 1024"]),
    ("negative MemoryLimit", haze_image, {"MemoryLimit": -1.0},
     ["MemoryLimit -1 must be finite and >= 0 (0: the available memory)"]),
    ("NaN MemoryLimit", haze_image, {"MemoryLimit": math.nan},
     ["MemoryLimit nan must be finite and >= 0"]),
    ("Albedo parameter 1.5", lambda: without("Albedo"), {"Albedo": 1.5},
     ["Albedo 1.5 must be in [0, 1]"]),
    ("NaN Albedo parameter", lambda: without("Albedo"), {"Albedo": math.nan},
     ["Albedo nan must be in [0, 1]"]),
    ("negative OpacityUnitDistance", haze_image, {"OpacityUnitDistance": -1.0},
     ["OpacityUnitDistance -1 must be finite and >= 0 (0: the mean voxel spacing)"]),
    ("NaN OpacityUnitDistance", haze_image, {"OpacityUnitDistance": math.nan},
     ["OpacityUnitDistance nan must be finite and >= 0"]),
    ("too many HierarchyLevels", haze_image, {"HierarchyLevels": 3},
     ["HierarchyLevels 3 is more than the 2 levels a grid of 4 x 4 x 4 voxels has"]),
    ("MemoryLimit exceeded", haze_image, {"MemoryLimit": 1e-6},
     ["the run needs an estimated ", " MiB for 64 voxels at FrameBufferSize 2, more than the 1e-06 "
      "MiB allowed (MemoryLimit, or the available memory)"]),
]


def new_filter(settings=None):
    """The filter on the CPU backend with FrameBufferSize 2 (fast), then `settings`: Set<Name>
    with the value (a tuple: the arguments)."""
    radiosity = vtkGlobalCubeRadiosity()
    radiosity.SetBackendToCPU()
    radiosity.SetFrameBufferSize(2)
    for name, value in (settings or {}).items():
        getattr(radiosity, "Set" + name)(*(value if isinstance(value, tuple) else (value,)))
    return radiosity


def output_contents(radiosity):
    """What the three outputs hold: points, point and cell arrays, hierarchy blocks, table rows."""
    image = radiosity.GetOutput()
    return {
        "points": image.GetNumberOfPoints(),
        "point arrays": image.GetPointData().GetNumberOfArrays(),
        "cell arrays": image.GetCellData().GetNumberOfArrays(),
        "hierarchy blocks": radiosity.GetHierarchyOutput().GetNumberOfBlocks(),
        "convergence rows": radiosity.GetConvergenceOutput().GetNumberOfRows(),
    }


def check_bad(label, radiosity, image, expected, reports):
    """The failures (strings) of one bad run: one clear error, nothing else, a failed Update(),
    empty outputs."""
    radiosity.SetInputData(image)
    succeeded = radiosity.GetExecutive().Update()
    failures = reports.check_one_clear_error(expected)
    if succeeded:
        failures.append("Update() reported success")
    contents = output_contents(radiosity)
    if any(contents.values()):
        failures.append(f"the outputs are not empty: {contents}")
    return [f"{label}: {failure}" for failure in failures]


def check_good(label, radiosity, image, reports):
    """The failures of a run that must succeed quietly with the result arrays."""
    radiosity.SetInputData(image)
    succeeded = radiosity.GetExecutive().Update()
    failures = reports.check_quiet()
    if not succeeded:
        failures.append("Update() reported failure")
    if radiosity.GetOutput().GetPointData().GetArray("IncidentRadiation") is None:
        failures.append(f"the output has no IncidentRadiation: {output_contents(radiosity)}")
    return [f"{label}: {failure}" for failure in failures]


def check_each_bad_input(reports):
    """Every bad case on a fresh filter."""
    failures = []
    for label, make_image, settings, expected in BAD_CASES:
        failures += check_bad(label, new_filter(settings), make_image(), expected, reports)
    return failures


def check_no_stale_output(reports):
    """One filter: good, bad input, good, a bad parameter, good, the input edited in place to be
    bad. Each bad run empties the outputs of the good one before it; each good run recovers."""
    radiosity = new_filter()
    image = haze_image()
    failures = check_good("first good run", radiosity, image, reports)
    failures += check_bad("NaN Source after a good run", radiosity,
                          with_value("Source", 5, math.nan),
                          ["has value nan at voxel 5 (i, j, k) = (1, 1, 0)"], reports)
    failures += check_good("good run after a bad input", radiosity, image, reports)
    radiosity.SetMemoryLimit(1e-6)
    failures += check_bad("MemoryLimit exceeded after a good run", radiosity, image,
                          ["the run needs an estimated "], reports)
    radiosity.SetMemoryLimit(0.0)
    failures += check_good("good run after a bad parameter", radiosity, image, reports)
    image.GetPointData().GetArray("Opacity").SetValue(3, 1.5)
    image.Modified()
    failures += check_bad("input edited in place after a good run", radiosity, image,
                          ["Opacity array 'Opacity' component 0 has value 1.5 at voxel 3"], reports)
    return failures


def main():
    # The test reports what it saw; VTK's own copy of every message on stderr would only repeat it.
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    reports = Reports()
    failures = check_each_bad_input(reports) + check_no_stale_output(reports)
    if failures:
        print("\n".join(failures))
        sys.exit(f"{len(failures)} failures")
    print(f"bad input OK: {len(BAD_CASES)} bad inputs each gave one clear error and empty outputs; "
          "no stale output after a good run")


if __name__ == "__main__":
    main()
