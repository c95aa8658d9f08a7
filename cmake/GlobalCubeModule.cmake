# Sources of the GlobalCube::GlobalCube module (included from the forwarding directory that
# vtk_module_build() adds; see the top-level CMakeLists.txt).
get_filename_component(_gc_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)

# The numerical core: plain C++, no pipeline code (testable with GoogleTest alone).
set(_gc_core
  CubeTables
  CellModel
  PhaseTables
  Medium
  DiffusionPreconditioner
  Relaxation
  Effects
  FlatSolver
  AccuracyPresets
  TransportBalance
  CpuSweep
  HaarPyramid
  MediumHierarchy
  HierarchicalSolver
  MonteCarlo
  SceneLibrary)
# The VTK pipeline layer.
set(_gc_filters
  vtkGlobalCubeVolumeAlgorithm
  vtkGlobalCubeRadiosity
  vtkGlobalCubeMonteCarlo
  vtkGlobalCubeScene)

set(_gc_sources)
set(_gc_headers)
set(_gc_private_headers "${_gc_root}/Filters/Core/VoxelTraversal.h"
  "${_gc_root}/Filters/Core/SweepOperator.h" "${_gc_root}/Filters/Core/Discretisation.h"
  "${_gc_root}/Filters/Core/FaceSlots.h")
foreach (_gc_name IN LISTS _gc_core)
  list(APPEND _gc_sources "${_gc_root}/Filters/Core/${_gc_name}.cxx")
  list(APPEND _gc_private_headers "${_gc_root}/Filters/Core/${_gc_name}.h")
endforeach ()
foreach (_gc_name IN LISTS _gc_filters)
  list(APPEND _gc_sources "${_gc_root}/Filters/${_gc_name}.cxx")
  list(APPEND _gc_headers "${_gc_root}/Filters/${_gc_name}.h")
endforeach ()
# The OpenGL layer: the headless context, the OpenGL backend and the pictures.
foreach (_gc_name IN ITEMS vtkGlobalCubeOffscreenWindow vtkGlobalCubeProjector
    vtkGlobalCubePictures)
  list(APPEND _gc_sources "${_gc_root}/Rendering/${_gc_name}.cxx")
  list(APPEND _gc_headers "${_gc_root}/Rendering/${_gc_name}.h")
endforeach ()
foreach (_gc_name IN ITEMS vtkGlobalCubeInputConversion vtkGlobalCubeSummary)
  list(APPEND _gc_sources "${_gc_root}/Filters/${_gc_name}.cxx")
  list(APPEND _gc_private_headers "${_gc_root}/Filters/${_gc_name}.h")
endforeach ()

# The OpenGL backend's fragment shaders, embedded as C strings.
include("${VTK_DIR}/vtkEncodeString.cmake")
foreach (_gc_shader IN ITEMS GlobalCubeCommon CellModel ExpandFS ProjectionFS SigmaFS ReductionFS
    MaximumFS RayMarchFS)
  vtk_encode_string(
    INPUT         "${_gc_root}/Rendering/Shaders/${_gc_shader}.glsl"
    NAME          "vtkGlobalCube${_gc_shader}"
    HEADER_OUTPUT _gc_shader_header
    SOURCE_OUTPUT _gc_shader_source)
  list(APPEND _gc_sources "${_gc_shader_source}")
  list(APPEND _gc_private_headers "${_gc_shader_header}")
endforeach ()

vtk_module_add_module(GlobalCube::GlobalCube
  SOURCES         ${_gc_sources}
  HEADERS         ${_gc_headers}
  PRIVATE_HEADERS ${_gc_private_headers})
vtk_module_include(GlobalCube::GlobalCube
  PUBLIC
    "$<BUILD_INTERFACE:${_gc_root}/Filters>"
    "$<BUILD_INTERFACE:${_gc_root}/Filters/Core>"
    "$<BUILD_INTERFACE:${_gc_root}/Rendering>")
# EGL makes the headless context (DESIGN.md §3).
find_package(OpenGL REQUIRED COMPONENTS EGL)
vtk_module_link(GlobalCube::GlobalCube PRIVATE OpenGL::EGL)
