add_executable(globalcube
  globalcube.cxx
  CommandLine.cxx
  BenchCommand.cxx)
target_link_libraries(globalcube
  PRIVATE
    GlobalCube::GlobalCube
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOXML)
vtk_module_autoinit(TARGETS globalcube MODULES VTK::IOXML)
install(TARGETS globalcube RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
