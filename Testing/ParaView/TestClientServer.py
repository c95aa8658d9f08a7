"""The plugin client-server: a pvserver on 2 MPI ranks, started here on a free localhost port, and
this pvpython as its client, which loads the plugin on the server, builds the lounge there, applies
the radiosity filter and fetches each rank's piece with its run summary. The summary must say the
2 ranks shared the sweeps and the run converged, and the pieces together must be the serial answer
of the VTK-level filter in this process. The server is stopped here, whatever the outcome.

    pvpython TestClientServer.py MPIRUN PVSERVER PLUGIN.so WORK_DIR
"""
import os
import signal
import socket
import subprocess
import sys
import time

import paraview.simple as pv
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkParallelCore import vtkDummyController

from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene

mpirun, pvserver, plugin, work = sys.argv[1:5]
RANKS, SCENE, SIZE = 2, "lounge", 16
SETTINGS = {"FrameBufferSize": 4, "HierarchyLevels": 2, "Backend": "CPU"}


def fail(message):
    print("FAIL: " + message, flush=True)
    sys.exit(1)


def free_port():
    # The kernel's choice of an unused port; pvserver binds it right after this socket closes.
    with socket.socket() as probe:
        probe.bind(("", 0))
        return probe.getsockname()[1]


def server_output():
    with open(log_name, errors="replace") as log:
        return log.read()


def wait_until_listening(server, deadline):
    # pvserver prints "Accepting connection(s)" once it listens; a probe connection instead would
    # be taken for a client, and fail its handshake.
    while time.monotonic() < deadline:
        if server.poll() is not None:
            fail("pvserver exited (status %d) before accepting connections" % server.returncode)
        if "Accepting connection(s)" in server_output():
            return
        time.sleep(0.2)
    fail("pvserver did not accept connections in time")


def server_environment():
    # pvpython is an MPI singleton of its own: its OMPI_ and PMIX_ variables would make mpirun
    # take itself for part of that job and exit silently, so mpirun gets the environment without
    # them (the two that let root run Open MPI stay).
    return {name: value for name, value in os.environ.items()
            if not name.startswith(("OMPI_", "PMIX_")) or name.startswith("OMPI_ALLOW_RUN_AS_ROOT")}


def session_processes(session):
    # mpirun puts each rank in a process group of its own, but all stay in mpirun's session.
    found = []
    for entry in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open("/proc/%s/stat" % entry) as stat:
                fields = stat.read().rsplit(")", 1)[1].split()  # state ppid pgrp session ...
        except OSError:
            continue  # gone meanwhile
        if int(fields[3]) == session:
            found.append(int(entry))
    return found


def stop(server, grace):
    # pvserver exits by itself once its client disconnects; after the grace time mpirun is asked
    # to stop (it passes SIGTERM on to the ranks), and whatever is left of its session is killed.
    try:
        server.wait(timeout=grace)
    except subprocess.TimeoutExpired:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            pass
    for pid in session_processes(server.pid):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    server.wait()


def serial_answer():
    # The VTK-level filter in this one process.
    scene = vtkGlobalCubeScene()
    scene.SetSceneName(SCENE)
    scene.SetSize(SIZE)
    solver = vtkGlobalCubeRadiosity()
    solver.SetController(vtkDummyController())
    solver.SetInputConnection(scene.GetOutputPort())
    solver.SetFrameBufferSize(SETTINGS["FrameBufferSize"])
    solver.SetHierarchyLevels(SETTINGS["HierarchyLevels"])
    solver.SetBackendToCPU()
    solver.Update()
    return solver.GetOutput()


def check_pieces(radiosity, expected):
    x0, x1, y0, y1, z0, z1 = expected.GetExtent()
    g = vtk_to_numpy(expected.GetPointData().GetArray("IncidentRadiation")).astype(float)
    g = g.reshape(z1 - z0 + 1, y1 - y0 + 1, x1 - x0 + 1, -1)  # the lounge's G is RGB
    covered = set()
    for rank in range(RANKS):
        piece = servermanager.Fetch(radiosity, rank)  # this rank's output alone, as an image
        summary = piece.GetFieldData()
        if summary.GetArray("Processes").GetValue(0) != RANKS:
            fail("rank %d: the run was not divided among %d processes" % (rank, RANKS))
        if summary.GetArray("Converged").GetValue(0) != 1:
            fail("rank %d: the run did not converge" % rank)
        a0, a1, b0, b1, c0, c1 = extent = piece.GetExtent()
        if a1 < a0 or extent == expected.GetExtent():
            fail("rank %d: its piece is %s, not a part of the volume" % (rank, extent))
        got = vtk_to_numpy(piece.GetPointData().GetArray("IncidentRadiation")).astype(float)
        want = g[c0 - z0:c1 - z0 + 1, b0 - y0:b1 - y0 + 1, a0 - x0:a1 - x0 + 1].reshape(got.shape)
        difference = abs(got - want).max() / abs(g).max()
        print("rank %d: extent %s, IncidentRadiation largest difference %.2e, %g s"
              % (rank, extent, difference, summary.GetArray("Seconds").GetValue(0)))
        if difference > 1e-6:
            fail("rank %d: IncidentRadiation differs from the serial answer by %.2e"
                 % (rank, difference))
        covered |= {(i, j, k) for i in range(a0, a1 + 1) for j in range(b0, b1 + 1)
                    for k in range(c0, c1 + 1)}
    if len(covered) != expected.GetNumberOfPoints():
        fail("the pieces cover %d of the %d points" % (len(covered), expected.GetNumberOfPoints()))


def run_on_server(expected):
    # On the server for the filter, and here too for the client-side class of its array domain.
    pv.LoadPlugin(plugin, remote=False)
    pv.LoadPlugin(plugin, remote=True)
    scene = pv.GlobalCubeScene(SceneName=SCENE, Size=SIZE)
    radiosity = pv.GlobalCubeRadiosity(Input=scene, **SETTINGS)
    radiosity.UpdatePipeline()
    check_pieces(radiosity, expected)


os.makedirs(work, exist_ok=True)
log_name = os.path.join(work, "pvserver.log")
expected = serial_answer()
port = free_port()
with open(log_name, "w") as log:
    server = subprocess.Popen(
        [mpirun, "-np", str(RANKS), "--oversubscribe", pvserver, "--server-port=%d" % port,
         "--force-offscreen-rendering"],
        stdout=log, stderr=subprocess.STDOUT, env=server_environment(), start_new_session=True)
passed = False
try:
    wait_until_listening(server, time.monotonic() + 60)
    if pv.Connect("localhost", port, timeout=30) is None:
        fail("no connection to pvserver on port %d" % port)
    run_on_server(expected)
    # servermanager's proxy namespaces hold the session, and its socket, until another
    # connection takes their place: the builtin one here, after which pvserver sees its client
    # leave and exits.
    pv.Disconnect()
    pv.Connect()
    stop(server, grace=30)
    passed = True
finally:
    stop(server, grace=0)
    if not passed:
        print("pvserver's output:\n" + server_output())
print("client-server OK: %d ranks on port %d, the serial answer; pvserver exited with status %d"
      % (RANKS, port, server.returncode))
