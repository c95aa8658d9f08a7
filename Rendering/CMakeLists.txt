# GlobalCube::Rendering: the headless EGL window and the pictures drawn into any render window.
set(classes
  vtkGlobalCubeOffscreenWindow
  vtkGlobalCubePictures)

vtk_module_add_module(GlobalCube::Rendering
  CLASSES ${classes})
# EGL makes the headless context (vtkGlobalCubeOffscreenWindow.h says why).
find_package(OpenGL REQUIRED COMPONENTS EGL)
vtk_module_link(GlobalCube::Rendering PRIVATE OpenGL::EGL)
