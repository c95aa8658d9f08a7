# The command-line programs: `globalcube` (scenes, the solve, the Monte Carlo reference, pictures)
# and, in Bench/, `globalcube-bench` (the studies behind docs/benchmarks.md and docs/accuracy.md).
# What both use -- the option parsing (CLI11), the files they read and write, the progress bar and
# the plots -- is the static library globalcube_command_line in Common/.
add_library(globalcube_command_line STATIC
  Common/ChildProcess.cxx
  Common/CommandLine.cxx
  Common/ErrorCollector.cxx
  Common/Files.cxx
  Common/Plot.cxx
  Common/ProgressBar.cxx
  Common/ReaderHazards.cxx)
target_include_directories(globalcube_command_line PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(globalcube_command_line
  PUBLIC
    GlobalCube::Core
    VTK::cli11
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
  PRIVATE
    GlobalCube::Rendering
    VTK::ChartsCore
    VTK::IOCore
    VTK::IOImage
    VTK::IOXML
    VTK::RenderingContext2D
    VTK::RenderingCore
    VTK::ViewsContext2D)
# The VTK modules whose object factories the programs need: the XML readers' and writers', the
# OpenGL rendering of the pictures and the plots, and the OpenGL sweep backend. The library's own
# sources create such objects too (the plots), so it is initialised as the programs are.
set(globalcube_command_line_autoinit
  GlobalCube::Filters GlobalCube::BackendOpenGL VTK::IOXML VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::RenderingContextOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS globalcube_command_line MODULES ${globalcube_command_line_autoinit})

add_executable(globalcube
  globalcube.cxx
  FilterRun.cxx
  MonteCarloCommand.cxx
  PictureCommand.cxx
  RunSummary.cxx
  SceneCommand.cxx
  SolveCommand.cxx)
target_link_libraries(globalcube
  PRIVATE
    globalcube_command_line
    GlobalCube::Filters
    GlobalCube::Rendering
    GlobalCube::BackendOpenGL
    VTK::IOXML
    VTK::nlohmannjson
    VTK::RenderingContextOpenGL2
    VTK::RenderingFreeType
    VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS globalcube MODULES ${globalcube_command_line_autoinit})
install(TARGETS globalcube RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

add_subdirectory(Bench)
