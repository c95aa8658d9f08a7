add_executable(globalcube
  globalcube.cxx
  CommandLine.cxx
  ReaderHazards.cxx
  ChildProcess.cxx
  BenchCommand.cxx
  Studies.cxx
  HierarchyStudies.cxx
  AlbedoStudy.cxx
  AccuracyStudy.cxx
  EffectsStudy.cxx
  Plot.cxx
  PictureCommand.cxx)
target_link_libraries(globalcube
  PRIVATE
    GlobalCube::Core
    GlobalCube::Filters
    GlobalCube::Rendering
    GlobalCube::BackendOpenGL
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOXML
    VTK::IOImage
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingAnnotation
    VTK::RenderingFreeType
    VTK::ChartsCore
    VTK::ViewsContext2D
    VTK::RenderingContext2D
    VTK::RenderingContextOpenGL2
    VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS globalcube MODULES GlobalCube::Filters GlobalCube::BackendOpenGL VTK::IOXML VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::RenderingContextOpenGL2 VTK::RenderingVolumeOpenGL2)
install(TARGETS globalcube RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
