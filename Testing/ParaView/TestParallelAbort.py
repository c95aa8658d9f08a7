"""An abort asked for on rank 0 alone, in a script every rank runs (`pvbatch --symmetric` under
mpirun): the radiosity filter (flat and hierarchical) and the Monte Carlo reference, divided
among the ranks, stop on every rank without a hang (the test's timeout) and leave no output,
whether the abort comes at the first progress report (the setup of the radiosity's operator,
which every rank finishes before the first sweep carries the abort) or later.

    mpirun -np N pvbatch --symmetric TestParallelAbort.py   (Testing/Python on PYTHONPATH)
"""
import sys

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from error_reports import Reports  # Testing/Python, on PYTHONPATH
from globalcube import vtkGlobalCubeMonteCarlo, vtkGlobalCubeRadiosity, vtkGlobalCubeScene

controller = vtkMultiProcessController.GetGlobalController()
ranks = controller.GetNumberOfProcesses()
rank = controller.GetLocalProcessId()
reports = Reports()

scene = vtkGlobalCubeScene()
scene.SetSceneName("haze-block")
scene.SetSize(12)
scene.Update()


def radiosity(levels):
    def make():
        solver = vtkGlobalCubeRadiosity()
        solver.SetFrameBufferSize(4)
        solver.SetHierarchyLevels(levels)
        return solver
    return make


def walk():
    solver = vtkGlobalCubeMonteCarlo()
    solver.SetHistories(400000)
    return solver


failures = []
for what, make in (("flat radiosity", radiosity(0)), ("hierarchical radiosity", radiosity(1)),
                   ("Monte Carlo", walk)):
    for after in (0.0, 0.3):
        solver = make()
        solver.SetInputData(scene.GetOutput())
        if rank == 0:
            def abort(caller, event, after=after):
                if caller.GetProgress() >= after:
                    caller.SetAbortExecute(1)
            solver.AddObserver(vtkCommand.ProgressEvent, abort)
        solver.Update()
        answered = solver.GetOutput().GetPointData().GetArray("IncidentRadiation") is not None
        if answered:
            failures.append("%s, abort at %g: an output was left" % (what, after))
        errors = [m for _, m in reports.errors]
        reports.errors, reports.warnings = [], []
        if errors:
            failures.append("%s, abort at %g: errors %s" % (what, after, errors))
for failure in failures:
    print("rank %d FAIL: %s" % (rank, failure))
if failures:
    sys.exit(1)
print("rank %d: parallel abort OK" % rank)
