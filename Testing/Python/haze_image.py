"""The small valid image the bad-input tests start from: N^3 voxels of grey haze with one emitting
voxel, as point arrays Source, Opacity and Albedo (Testing/Python and Testing/ParaView)."""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

N = 4  # the test images have N^3 voxels (point data)


def point_array(name, values):
    """A named VTK array (of the numpy array's type) holding `values`, one row a tuple."""
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    array.SetName(name)
    return array


def haze_image():
    """A valid N^3 image: one emitting voxel in a grey haze, Source, Opacity and Albedo arrays."""
    image = vtkImageData()
    image.SetDimensions(N, N, N)
    image.SetSpacing(0.25, 0.25, 0.25)
    source = np.zeros(N**3, dtype=np.float32)
    source[21] = 1.0
    for name, values in (
        ("Source", source),
        ("Opacity", np.full(N**3, 0.5, dtype=np.float32)),
        ("Albedo", np.full(N**3, 0.5, dtype=np.float32)),
    ):
        image.GetPointData().AddArray(point_array(name, values))
    return image
