"""The Monte Carlo reference divided among MPI ranks, as a VTK Python script that every rank runs
(`pvbatch --symmetric` under mpirun, the global controller a vtkMPIController): each rank runs
every N-th batch, and the tallies summed over all give every rank the serial estimate, to
round-off; the field data says among how many ranks the walk was divided.

    mpirun -np N pvbatch --symmetric TestParallelMonteCarlo.py SCENE SIZE HISTORIES
"""
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkParallelCore import vtkDummyController, vtkMultiProcessController

from globalcube import vtkGlobalCubeMonteCarlo, vtkGlobalCubeScene

scene_name, size, histories = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
controller = vtkMultiProcessController.GetGlobalController()
ranks = controller.GetNumberOfProcesses()
rank = controller.GetLocalProcessId()

scene = vtkGlobalCubeScene()
scene.SetSceneName(scene_name)
scene.SetSize(size)
scene.Update()


def walk(alone):
    walker = vtkGlobalCubeMonteCarlo()
    if alone:
        walker.SetController(vtkDummyController())  # this rank alone
    walker.SetInputData(scene.GetOutput())
    walker.SetHistories(histories)
    walker.Update()
    return walker.GetOutput()


def array(image, name):
    return vtk_to_numpy(image.GetPointData().GetArray(name)).astype(float)


divided = walk(alone=False)
serial = walk(alone=True)
processes = divided.GetFieldData().GetArray("Processes").GetValue(0)
assert processes == ranks, (processes, ranks)
assert serial.GetFieldData().GetArray("Processes").GetValue(0) == 1
for name in ("IncidentRadiation", "IncidentRadiationError"):
    a, b = array(divided, name), array(serial, name)
    difference = abs(a - b).max() / abs(b).max()
    print("rank %d of %d, %s: largest difference to the serial walk %.2e" % (rank, ranks, name,
                                                                            difference))
    assert difference <= 1e-9, (name, difference)
for name in ("TotalEmittedPower", "TotalAbsorbedPower", "TotalEscapedPower"):
    a = divided.GetFieldData().GetArray(name).GetTuple(0)
    b = serial.GetFieldData().GetArray(name).GetTuple(0)
    assert all(abs(x - y) <= 1e-9 * abs(y) for x, y in zip(a, b)), (name, a, b)
# Every rank holds the same estimate: rank 0 gathers the others' sums of G.
total = array(divided, "IncidentRadiation").sum()
sums = [0.0] * ranks
if ranks > 1:
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    mine = vtkDoubleArray()
    mine.InsertNextValue(total)
    everyone = vtkDoubleArray()
    controller.AllGather(mine, everyone)
    sums = [everyone.GetValue(r) for r in range(ranks)]
    assert all(s == sums[0] for s in sums), sums
print("parallel Monte Carlo OK")
