"""The filter under ParaView's MPI (pvbatch on N ranks): every rank's output is its own piece of the
volume, computed with the light of the whole volume, so that the pieces written by a parallel
writer are the serial answer. The input comes from piece-aware readers: an XML image (.vti) and
the same volume written as a .pvti in three pieces. Every rank's Hierarchy port is the serial
one.

    mpirun -np N pvbatch TestParallelPieces.py PLUGIN.so WORK_DIR SCENE SIZE LEVELS [BACKEND]
"""
import os
import sys
from xml.etree import ElementTree

import paraview.simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOParallelXML import vtkXMLPImageDataWriter
from vtkmodules.vtkIOXML import (vtkXMLImageDataReader, vtkXMLImageDataWriter,
                                 vtkXMLPImageDataReader)
from vtkmodules.vtkParallelCore import vtkDummyController, vtkMultiProcessController

from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene

plugin, work, scene_name, size, levels = sys.argv[1:6]
backend = sys.argv[6] if len(sys.argv) > 6 else "Auto"
size, levels = int(size), int(levels)
pv.LoadPlugin(plugin)
ranks = vtkMultiProcessController.GetGlobalController().GetNumberOfProcesses()
work = os.path.join(work, "%s-%d-ranks-%s" % (scene_name, ranks, backend))
os.makedirs(work, exist_ok=True)
SETTINGS = {"FrameBufferSize": 4, "HierarchyLevels": levels}

scene = vtkGlobalCubeScene()
scene.SetSceneName(scene_name)
scene.SetSize(size)
scene.Update()
whole = os.path.join(work, "scene.vti")
writer = vtkXMLImageDataWriter()
writer.SetFileName(whole)
writer.SetInputData(scene.GetOutput())
writer.Write()
pieces = os.path.join(work, "scene.pvti")
writer = vtkXMLPImageDataWriter()
writer.SetController(vtkDummyController())  # written here alone, not by every rank
writer.SetFileName(pieces)
writer.SetInputData(scene.GetOutput())
writer.SetNumberOfPieces(3)
writer.SetEndPiece(2)
writer.Write()

# The serial answer: the VTK-level filter in this one process (the script runs on rank 0).
serial = vtkGlobalCubeRadiosity()
serial.SetController(vtkDummyController())  # run here alone, not by every rank
serial.SetInputData(scene.GetOutput())
for name, value in SETTINGS.items():
    getattr(serial, "Set" + name)(value)
getattr(serial, "SetBackendTo" + backend)()
serial.Update()
expected = serial.GetOutput()


def array(image, name):
    return vtk_to_numpy(image.GetPointData().GetArray(name)).astype(float)


def check_hierarchy(radiosity):
    """Every rank's Hierarchy port (the whole hierarchy on each) is the serial one."""
    serial_blocks = serial.GetOutputDataObject(1)
    for rank in range(ranks):
        blocks = pv.servermanager.Fetch(radiosity, rank, idx=1)
        assert blocks.GetNumberOfBlocks() == serial_blocks.GetNumberOfBlocks(), rank
        for b in range(blocks.GetNumberOfBlocks()):
            got, want = blocks.GetBlock(b), serial_blocks.GetBlock(b)
            assert got.GetExtent() == want.GetExtent(), (rank, b)
            for name in ("IsLeaf", "RefinedBy", "Radiosity"):
                a = vtk_to_numpy(got.GetCellData().GetArray(name)).astype(float)
                e = vtk_to_numpy(want.GetCellData().GetArray(name)).astype(float)
                difference = abs(a - e).max() / max(abs(e).max(), 1e-30)
                assert difference <= 1e-6, ("Hierarchy", rank, b, name, difference)
    print("%d ranks: every rank's Hierarchy port is the serial one (%d levels)"
          % (ranks, serial_blocks.GetNumberOfBlocks()))


for reader in (pv.OpenDataFile(whole), pv.OpenDataFile(pieces)):
    radiosity = pv.GlobalCubeRadiosity(Input=reader, Backend=backend, **SETTINGS)
    result = os.path.join(work, "result-%s.pvti" % reader.GetXMLName())
    pv.SaveData(result, proxy=radiosity)
    files = [os.path.join(os.path.dirname(result), piece.get("Source"))
             for piece in ElementTree.parse(result).iter("Piece")]
    assert len(files) == ranks, (files, ranks)
    whole_extent = expected.GetExtent()
    for file in files:
        piece = vtkXMLImageDataReader()
        piece.SetFileName(file)
        piece.Update()
        # Each rank wrote its own piece only, with the whole run's summary.
        assert ranks == 1 or piece.GetOutput().GetExtent() != whole_extent, file
        summary = piece.GetOutput().GetFieldData()
        assert summary.GetArray("Processes").GetValue(0) == ranks, file  # the work was divided
        ran = summary.GetAbstractArray("Backend").GetValue(0)
        assert backend == "Auto" or ran == backend, (file, ran, backend)
        for name in ("TotalEmittedPower", "TotalAbsorbedPower", "TotalEscapedPower", "Iterations"):
            piece_value = summary.GetArray(name).GetTuple(0)
            serial_value = expected.GetFieldData().GetArray(name).GetTuple(0)
            assert piece_value == serial_value, (name, file, piece_value, serial_value)
    written = vtkXMLPImageDataReader()
    written.SetFileName(result)
    written.Update()
    got = written.GetOutput()
    assert got.GetExtent() == whole_extent, (got.GetExtent(), whole_extent)
    for name in ("Radiosity", "IncidentRadiation", "AbsorbedPower", "RadiosityFaces"):
        a, b = array(got, name), array(expected, name)
        difference = abs(a - b).max() / abs(b).max()
        print("%s, %d ranks, %s: largest difference %.2e" % (reader.GetXMLName(), ranks, name,
                                                             difference))
        assert difference <= 1e-6, (name, difference)
    check_hierarchy(radiosity)
    pv.Delete(radiosity)
print("parallel pieces OK")
