"""globalcube: volume radiosity with the hierarchical global cube, for VTK.

    from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene

The classes of the C++ modules GlobalCube::Filters (vtkGlobalCubeRadiosity, vtkGlobalCubeMonteCarlo,
vtkGlobalCubeScene, vtkGlobalCubeSweepBackend), GlobalCube::Rendering (vtkGlobalCubeOffscreenWindow)
and GlobalCube::BackendOpenGL (vtkGlobalCubeOpenGLSweepBackend, which the import registers as the
filters' OpenGL backend); they take and give vtkmodules objects.
"""
from .vtkGlobalCubeFilters import *  # noqa: F401,F403
from .vtkGlobalCubeRendering import *  # noqa: F401,F403
from .vtkGlobalCubeBackendOpenGL import *  # noqa: F401,F403
