cmake_minimum_required(VERSION 3.16)
project(GlobalCube VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # VTK's debug test drivers enable floating-point exceptions that Mesa trips: default to an optimised build.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
find_program(GLOBALCUBE_CCACHE ccache)
if (GLOBALCUBE_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${GLOBALCUBE_CCACHE}")
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(BUILD_SHARED_LIBS ON)
# Installed programs find the library beside them, under any prefix (the Python module: see
# Wrapping/Python).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The system Python, which ParaView's VTK modules are built for (a python3 earlier on PATH, e.g.
# pyenv's, does not see /usr/lib/python3/dist-packages).
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif ()
# ParaView 5.11's VTK: VTK::mpi needs MPI::MPI_C to exist; ParaView's server
# manager components build the plugin (no components would drag in Qt5 Svg/Help).
find_package(MPI COMPONENTS C)
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingViews)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonSystem IOXML
  RenderingCore RenderingOpenGL2 glew FiltersSources IOImage ImagingCore TestingRendering
  RenderingAnnotation RenderingFreeType ChartsCore ViewsContext2D RenderingContext2D
  RenderingContextOpenGL2 RenderingVolume RenderingVolumeOpenGL2 ParallelMPI Python)
# The Python wrapping builds against the system Python that ParaView's VTK was built for.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)

# The modules, one folder each: the core of the method, the VTK filters, the headless rendering,
# the OpenGL backend (which implements the filters' sweep backend through VTK's object factory)
# and the plugin's server-manager classes.
# VTK_MODULE_AUTOINIT comes from vtkAutoInit.h: the module headers of GlobalCube::Filters (which is
# IMPLEMENTABLE) and of its implementations include it.
set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")
vtk_module_scan(
  MODULE_FILES
    "${CMAKE_SOURCE_DIR}/Core/vtk.module"
    "${CMAKE_SOURCE_DIR}/Filters/vtk.module"
    "${CMAKE_SOURCE_DIR}/Rendering/vtk.module"
    "${CMAKE_SOURCE_DIR}/Backends/OpenGL/vtk.module"
    "${CMAKE_SOURCE_DIR}/Plugin/ServerManager/vtk.module"
  REQUEST_MODULES   GlobalCube::Core GlobalCube::Filters GlobalCube::Rendering
                    GlobalCube::BackendOpenGL GlobalCube::ServerManager
  PROVIDES_MODULES  globalcube_modules
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES           ${globalcube_modules}
  INSTALL_EXPORT    GlobalCube
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/globalcube")

# Python: package `globalcube`, importable by /usr/bin/python3 with the build tree's package
# directory on PYTHONPATH, and installed into the system's dist-packages.
add_subdirectory(Wrapping/Python)

add_subdirectory(Apps)

# The ParaView plugin (Plugin/paraview.plugin) around the module built above.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  globalcube_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS           ${globalcube_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  TARGET            GlobalCube::Plugins)

include(CTest)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
