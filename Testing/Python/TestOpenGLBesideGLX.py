"""The OpenGL backend in a process that already holds an X/GLX context (a VTK render window on the
X display, as the ParaView GUI has): the headless EGL context cannot be made current there, so the
backend runs on an offscreen window of VTK's factory, and gives the CPU backend's answer to 1e-4.

    xvfb-run /usr/bin/python3 TestOpenGLBesideGLX.py   (globalcube on PYTHONPATH)
"""
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the X window of VTK's factory)

from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene

window = vtkRenderWindow()
window.AddRenderer(vtkRenderer())
window.SetSize(64, 64)
window.Render()  # its GLX context is now current on this thread
if "GLX" not in window.GetClassName() and "X" not in window.GetClassName():
    sys.exit(f"expected an X window, got {window.GetClassName()}")

scene = vtkGlobalCubeScene()
scene.SetSceneName("haze-block")
scene.SetSize(10)
results = {}
for backend in ("CPU", "OpenGL"):
    radiosity = vtkGlobalCubeRadiosity()
    radiosity.SetInputConnection(scene.GetOutputPort())
    radiosity.SetFrameBufferSize(4)
    radiosity.SetConvergenceTolerance(1e-6)
    getattr(radiosity, "SetBackendTo" + backend)()
    radiosity.Update()
    output = radiosity.GetOutput()
    ran = output.GetFieldData().GetAbstractArray("Backend")
    if ran is None or ran.GetValue(0) != backend:
        sys.exit(f"Backend {backend} did not run")
    results[backend] = vtk_to_numpy(output.GetPointData().GetArray("IncidentRadiation"))
    if backend == "OpenGL":
        device = output.GetFieldData().GetAbstractArray("Device").GetValue(0)
        print("OpenGL device:", device)
window.Render()  # the window's own context still renders

cpu, gl = results["CPU"], results["OpenGL"]
bright = cpu > 1e-3 * cpu.max()
worst = (abs(gl - cpu)[bright] / cpu[bright]).max()
if worst > 1e-4:
    sys.exit(f"OpenGL and CPU differ by {worst:.3g} (relative) beside the GLX context")
print(f"OpenGL beside GLX OK: largest relative difference of G {worst:.2e}")
