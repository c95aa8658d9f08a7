"""A ParaView render view of the plugin's output compared with its baseline (vtkTesting,
threshold 10; a failing run leaves the image and the difference in TEMPORARY_DIRECTORY).
ParaView's views need an X server: ctest runs this under xvfb-run, which starts Xvfb for this
test only and stops it after.

    pvpython TestRenderView.py PLUGIN.so BASELINE.png TEMPORARY_DIRECTORY
"""
import os
import sys

import paraview.simple as pv
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

from lounge_pipeline import lounge_radiosity

plugin, baseline, temporary = sys.argv[1:4]
radiosity = lounge_radiosity(plugin, size=16, levels=1)

view = pv.CreateRenderView()
view.ViewSize = [400, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.12]
display = pv.Show(radiosity, view)
display.Representation = "Slice"
display.SliceMode = "XZ Plane"
display.Slice = 8
pv.ColorBy(display, ("POINTS", "Radiosity", "X"))
lut = pv.GetColorTransferFunction("Radiosity")
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(1e-3, 20.0)  # positive before the log scale: opaque interiors are 0
lut.UseLogScale = 1
view.CameraPosition = [0.5, -2.0, 0.5]
view.CameraFocalPoint = [0.5, 0.5, 0.5]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()

os.makedirs(temporary, exist_ok=True)
shot = os.path.join(temporary, "ParaViewLoungeSlice.png")
pv.SaveScreenshot(shot, view, ImageResolution=[400, 300])
reader = vtkPNGReader()
reader.SetFileName(shot)
testing = vtkTesting()
for argument in ("-V", baseline, "-T", temporary):
    testing.AddArgument(argument)
passed = testing.RegressionTest(reader, 10.0) == vtkTesting.PASSED
pv.Delete(view)
if not passed:
    sys.exit(f"the render view differs from {baseline} (see {temporary})")
print("render view OK")
