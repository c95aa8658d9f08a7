"""Bad input on one MPI rank only, in a script every rank runs (`pvbatch --symmetric` under
mpirun): the radiosity filter and the Monte Carlo reference, divided among the ranks, must give
every rank one clear error that names the rank the input is bad on and what is wrong, leave no
output, and not hang (the test's timeout); inputs that differ between the ranks, each valid, get
one clear error on every rank too, and so does a run that exceeds the MemoryLimit of one rank. A
good run after the bad ones gives the answer again.

    mpirun -np N pvbatch --symmetric TestParallelBadInput.py   (Testing/Python on PYTHONPATH)
"""
import math
import sys

from vtkmodules.vtkParallelCore import vtkMultiProcessController

from error_reports import EXECUTIVE_NOTICE, Reports  # Testing/Python, on PYTHONPATH
from globalcube import vtkGlobalCubeMonteCarlo, vtkGlobalCubeRadiosity
from haze_image import haze_image

controller = vtkMultiProcessController.GetGlobalController()
ranks = controller.GetNumberOfProcesses()
rank = controller.GetLocalProcessId()
last = ranks - 1
reports = Reports()


def nan_source_on_the_last_rank():
    image = haze_image()
    if rank == last:
        image.GetPointData().GetArray("Source").SetValue(5, math.nan)
    return image


def brighter_on_the_last_rank():
    image = haze_image()
    if rank == last:
        image.GetPointData().GetArray("Source").SetValue(21, 2.0)
    return image


def small_memory_limit_on_the_last_rank(solver):
    if rank == last:
        solver.SetMemoryLimit(1e-6)


# (what, input, the error every rank reports or None, the filters it applies to, set-up per rank)
CASES = [
    ("NaN Source on rank %d only" % last, nan_source_on_the_last_rank,
     ["process %d of %d: " % (last, ranks), "Source array 'Source' component 0 has value nan at voxel 5"],
     (vtkGlobalCubeRadiosity, vtkGlobalCubeMonteCarlo), None),
    ("a brighter Source on rank %d only" % last, brighter_on_the_last_rank,
     ["the %d processes have different inputs" % ranks],
     (vtkGlobalCubeRadiosity, vtkGlobalCubeMonteCarlo), None),
    ("a MemoryLimit the run exceeds on rank %d only" % last, haze_image,
     ["process %d of %d: the run needs an estimated" % (last, ranks), "MiB on each process"],
     (vtkGlobalCubeRadiosity,), small_memory_limit_on_the_last_rank),
    ("the same good input on every rank", haze_image, None,
     (vtkGlobalCubeRadiosity, vtkGlobalCubeMonteCarlo), None),
]
failures = []
for filter_class in (vtkGlobalCubeRadiosity, vtkGlobalCubeMonteCarlo):
    name = filter_class.__name__
    for what, image, expected, filters, configure in CASES:
        if filter_class not in filters:
            continue
        solver = filter_class()
        if filter_class is vtkGlobalCubeRadiosity:
            solver.SetFrameBufferSize(2)
        else:
            solver.SetHistories(2000)
        if configure:
            configure(solver)
        solver.SetInputData(image())
        solver.Update()
        output = solver.GetOutput()
        own = [m for reporter, m in reports.errors if reporter == name]
        others = [f"{r}: {m}" for r, m in reports.errors if r != name and EXECUTIVE_NOTICE not in m]
        reports.errors, reports.warnings = [], []
        answered = output.GetPointData().GetArray("IncidentRadiation") is not None
        if expected is None:
            if own or others or not answered:
                failures.append(f"{name}, {what}: errors {own + others}, answered {answered}")
            continue
        if len(own) != 1 or not all(text in own[0] for text in expected):
            failures.append(f"{name}, {what}: {own} instead of one error with {expected}")
        if others:
            failures.append(f"{name}, {what}: further errors {others}")
        if answered:
            failures.append(f"{name}, {what}: an output was left")
for failure in failures:
    print("rank %d FAIL: %s" % (rank, failure))
if failures:
    sys.exit(1)
print("rank %d: parallel bad input OK" % rank)
