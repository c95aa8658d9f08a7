# globalcube-bench: the studies (Studies.h), a tool of this repository's docs, not installed.
include("${VTK_DIR}/vtkEncodeString.cmake")
# The ray-march limit's fragment shader, embedded as a C string.
vtk_encode_string(
  INPUT         "Shaders/RayMarchFS.glsl"
  NAME          "vtkGlobalCubeRayMarchFS"
  HEADER_OUTPUT ray_march_header
  SOURCE_OUTPUT ray_march_source)

add_executable(globalcube-bench
  globalcube-bench.cxx
  AccuracyStudy.cxx
  AlbedoStudy.cxx
  EffectsStudy.cxx
  HierarchyStudies.cxx
  Measures.cxx
  MonteCarloStudy.cxx
  MpiStudy.cxx
  RayMarchLimit.cxx
  ScaleStudy.cxx
  Study.cxx
  StudyOptions.cxx
  SweepStudies.cxx
  "${ray_march_source}")
target_include_directories(globalcube-bench PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(globalcube-bench
  PRIVATE
    globalcube_command_line
    GlobalCube::Core
    GlobalCube::Filters
    GlobalCube::Rendering
    GlobalCube::BackendOpenGL
    VTK::CommonCore
    VTK::IOXML
    VTK::ParallelMPI
    VTK::RenderingContextOpenGL2
    VTK::RenderingFreeType
    VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2
    VTK::glew
    VTK::opengl)
vtk_module_autoinit(TARGETS globalcube-bench MODULES ${globalcube_command_line_autoinit})
