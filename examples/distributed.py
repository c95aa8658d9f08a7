#!/usr/bin/python3
"""Compute a scene's radiosity divided among MPI ranks from a VTK Python script that every rank
runs, and write the answer as a parallel image (.pvti, a piece per rank).

    mpirun -np 2 --oversubscribe /usr/bin/python3 examples/distributed.py OUT_DIR

(as root, with OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; the globalcube package
on PYTHONPATH, e.g. build/lib/python3.11/dist-packages). Every rank builds the lounge, the ranks
share the sweeps of one run through the filter's Controller, and each writes its own piece of
the answer. Rank 0 prints the run summary; the script exits non-zero on every rank when the run
was not divided or does not balance its energy.
"""
import os
import sys

from mpi4py import MPI  # noqa: F401 (initialises MPI before VTK's controller attaches to it)
from vtkmodules.vtkIOParallelXML import vtkXMLPImageDataWriter
from vtkmodules.vtkParallelMPI import vtkMPIController

from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene

controller = vtkMPIController()
controller.Initialize()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
out = sys.argv[1]
os.makedirs(out, exist_ok=True)

scene = vtkGlobalCubeScene()
scene.SetSceneName("lounge")
scene.SetSize(24)
radiosity = vtkGlobalCubeRadiosity()
radiosity.SetController(controller)  # the ranks that share the run
radiosity.SetInputConnection(scene.GetOutputPort())
radiosity.SetFrameBufferSize(8)
radiosity.SetHierarchyLevels(2)

# The parallel writer asks each rank for its own piece; the filter computes it with the light of
# the whole volume.
writer = vtkXMLPImageDataWriter()
writer.SetController(controller)
writer.SetInputConnection(radiosity.GetOutputPort())
writer.SetFileName(os.path.join(out, "lounge.pvti"))
writer.SetNumberOfPieces(ranks)
writer.SetStartPiece(rank)
writer.SetEndPiece(rank)
writer.Write()

summary = radiosity.GetOutput().GetFieldData()
value = lambda name: summary.GetArray(name).GetValue(0)  # noqa: E731
if rank == 0:
    for name in ("Processes", "Iterations", "Converged", "Seconds", "EnergyBalanceError"):
        print("%s: %g" % (name, value(name)))
    print("wrote %s" % writer.GetFileName())
if value("Processes") != ranks or abs(value("EnergyBalanceError")) > 1e-3:
    print("rank %d: the run was not divided among the %d ranks, or its energy does not balance"
          % (rank, ranks))
    sys.exit(1)
controller.Finalize()
