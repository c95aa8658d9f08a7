# GlobalCube::BackendOpenGL: the OpenGL implementation of vtkGlobalCubeSweepBackend, registered with
# VTK's object factory (the module's autoinit), as RenderingVolumeOpenGL2 does for RenderingVolume.
set(classes
  vtkGlobalCubeOpenGLSweepBackend)

vtk_object_factory_declare(
  BASE      vtkGlobalCubeSweepBackend
  OVERRIDE  vtkGlobalCubeOpenGLSweepBackend)
vtk_object_factory_configure(
  SOURCE_FILE  factory_source
  HEADER_FILE  factory_header
  EXPORT_MACRO "VTKGLOBALCUBEBACKENDOPENGL_EXPORT")

# The fragment shaders, embedded as C strings.
include("${VTK_DIR}/vtkEncodeString.cmake")
set(shader_sources)
set(shader_headers)
foreach (shader IN ITEMS GlobalCubeCommon CellModel ExpandFS MultiLevelRay ProjectionFS SigmaFS
    ReductionFS MaximumFS)
  vtk_encode_string(
    INPUT         "Shaders/${shader}.glsl"
    NAME          "vtkGlobalCube${shader}"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND shader_sources "${shader_source}")
  list(APPEND shader_headers "${shader_header}")
endforeach ()

vtk_module_add_module(GlobalCube::BackendOpenGL
  CLASSES         ${classes}
  SOURCES         ${factory_source} ${shader_sources}
  PRIVATE_HEADERS ${factory_header} ${shader_headers})
# Xlib: whether an X display can be opened before VTK's X window is asked for one.
find_package(X11 REQUIRED)
vtk_module_link(GlobalCube::BackendOpenGL PRIVATE X11::X11)
