"""globalcube: volume radiosity with the hierarchical global cube, for VTK.

    from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene

The classes are those of the C++ module GlobalCube::GlobalCube (vtkGlobalCubeRadiosity,
vtkGlobalCubeMonteCarlo, vtkGlobalCubeScene, vtkGlobalCubeOffscreenWindow,
vtkGlobalCubeProjector); they take and give vtkmodules objects.
"""
from .vtkGlobalCube import *  # noqa: F401,F403
