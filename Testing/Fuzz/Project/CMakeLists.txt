# The libFuzzer target FuzzImageInput, a project of its own because it is compiled by clang++ while
# the main project is compiled by g++. Configured by ../RunFuzz.cmake with the initial cache that
# ../CMakeLists.txt writes into the main build tree (compilers, VTK_DIR, the module's sources,
# include directories and link libraries).
cmake_minimum_required(VERSION 3.16)
project(GlobalCubeFuzz LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT GLOBALCUBE_FUZZ_MODULES OR NOT GLOBALCUBE_FUZZ_APPS_DIR)
  message(FATAL_ERROR "GLOBALCUBE_FUZZ_MODULES is not set: configure with -C <main build>/Testing/"
    "Fuzz/InitialCache.cmake")
endif ()
# The modules' sources (absolute), include directories and link libraries, in one list each; the
# modules themselves are compiled here, so their GlobalCube:: targets are not linked.
set(_gc_module_sources)
set(_gc_include_dirs)
set(_gc_module_libraries)
foreach (_gc_module IN LISTS GLOBALCUBE_FUZZ_MODULES)
  foreach (_gc_source IN LISTS GLOBALCUBE_FUZZ_${_gc_module}_SOURCES)
    if (NOT IS_ABSOLUTE "${_gc_source}")
      set(_gc_source "${GLOBALCUBE_FUZZ_${_gc_module}_SOURCE_DIR}/${_gc_source}")
    endif ()
    list(APPEND _gc_module_sources "${_gc_source}")
  endforeach ()
  list(APPEND _gc_include_dirs ${GLOBALCUBE_FUZZ_${_gc_module}_INCLUDE_DIRS})
  list(APPEND _gc_module_libraries ${GLOBALCUBE_FUZZ_${_gc_module}_LIBRARIES})
endforeach ()
list(FILTER _gc_module_libraries EXCLUDE REGEX "^GlobalCube::")
set(GLOBALCUBE_FUZZ_SANITIZERS "fuzzer" CACHE STRING "-fsanitize= list (fuzzer[,address])")

# The VTK modules the module links, and those the command line's reading code needs (as in the
# main project, VTK::mpi needs MPI::MPI_C to exist).
set(_gc_components CommonCore CommonDataModel CommonExecutionModel IOCore IOXML IOImage RenderingCore)
set(_gc_other_libraries)
foreach (_gc_library IN LISTS _gc_module_libraries)
  if (_gc_library MATCHES "^VTK::(.+)$")
    list(APPEND _gc_components "${CMAKE_MATCH_1}")
  else ()
    list(APPEND _gc_other_libraries "${_gc_library}")
  endif ()
endforeach ()
list(REMOVE_DUPLICATES _gc_components)
find_package(MPI COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS ${_gc_components})
if ("OpenGL::EGL" IN_LIST _gc_other_libraries)
  find_package(OpenGL REQUIRED COMPONENTS EGL)
endif ()

# The module is compiled again here, with the target, rather than linked as the g++-built
# library: libFuzzer's coverage feedback needs clang's instrumentation in the code under test.
list(FILTER _gc_module_sources INCLUDE REGEX "\\.cxx$")
list(REMOVE_DUPLICATES _gc_include_dirs)

add_executable(FuzzImageInput
  "${CMAKE_CURRENT_SOURCE_DIR}/../FuzzImageInput.cxx"
  "${GLOBALCUBE_FUZZ_APPS_DIR}/Files.cxx" # the command line's own ReadImage
  "${GLOBALCUBE_FUZZ_APPS_DIR}/ErrorCollector.cxx"
  "${GLOBALCUBE_FUZZ_APPS_DIR}/ReaderHazards.cxx"
  "${GLOBALCUBE_FUZZ_APPS_DIR}/ChildProcess.cxx"
  ${_gc_module_sources})
# Their warnings are the main build's business (g++, its own flags).
set_source_files_properties("${GLOBALCUBE_FUZZ_APPS_DIR}/Files.cxx"
  "${GLOBALCUBE_FUZZ_APPS_DIR}/ErrorCollector.cxx" "${GLOBALCUBE_FUZZ_APPS_DIR}/ReaderHazards.cxx"
  "${GLOBALCUBE_FUZZ_APPS_DIR}/ChildProcess.cxx"
  ${_gc_module_sources} PROPERTIES COMPILE_OPTIONS -w)
target_include_directories(FuzzImageInput PRIVATE "${GLOBALCUBE_FUZZ_APPS_DIR}" ${_gc_include_dirs})
list(TRANSFORM _gc_components PREPEND "VTK::" OUTPUT_VARIABLE _gc_vtk_libraries)
target_link_libraries(FuzzImageInput PRIVATE ${_gc_vtk_libraries} ${_gc_other_libraries})
vtk_module_autoinit(TARGETS FuzzImageInput MODULES ${_gc_vtk_libraries})
# -O1 -g: fast enough, and stack traces that point at lines.
target_compile_options(FuzzImageInput PRIVATE -O1 -g -fno-omit-frame-pointer
  "-fsanitize=${GLOBALCUBE_FUZZ_SANITIZERS}")
target_link_options(FuzzImageInput PRIVATE "-fsanitize=${GLOBALCUBE_FUZZ_SANITIZERS}")
