find_package(GTest REQUIRED)
include(GoogleTest)

# The reference solutions (Testing/Data/Reference/README.md says where each comes from).
set(GLOBALCUBE_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/Testing/Data/Reference")

# _gc_add_gtest(<name> LIBRARIES <library>...): a GoogleTest executable <name> from <name>.cxx in
# the current folder, linked with the libraries, the core's test helpers and the reference data.
function(_gc_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 _gc "" "" "LIBRARIES")
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE ${_gc_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE "${CMAKE_SOURCE_DIR}/Core/Testing/Cxx")
  target_compile_definitions(${name} PRIVATE
    GLOBALCUBE_REFERENCE_DIR="${GLOBALCUBE_REFERENCE_DIR}")
endfunction()

# _gc_discover_tests(<target> TIMEOUT <s> [SUFFIX <suffix>] [LABEL <label>] [HEADLESS|THREADED]
#                    [ENVIRONMENT <VAR=value>...])
# gtest_discover_tests with an environment. gtest_discover_tests (CMake 3.25) flattens a
# list-valued property (ENVIRONMENT "A=1;B=2" gives ENVIRONMENT A=1 and a stray property "B=2"),
# so the environment is set after discovery, by a script that ctest reads after the discovered
# tests.
# HEADLESS: no DISPLAY, no X server, for everything that draws or computes with OpenGL; and Mesa's
# llvmpipe rasterizes on the calling thread (LP_NUM_THREADS=0): faster on these small grids, and
# clear of the heap corruption Mesa 22.3 shows with its rasterizer threads (docs/method.md §7b).
# THREADED: headless with llvmpipe's default threads (the .OpenGLThreads cases under label long).
set(_gc_headless "DISPLAY=unset:;LP_NUM_THREADS=set:0")
function(_gc_discover_tests target)
  cmake_parse_arguments(PARSE_ARGV 1 _gc "HEADLESS;THREADED" "SUFFIX;TIMEOUT;LABEL" "ENVIRONMENT")
  string(MAKE_C_IDENTIFIER "_gc_tests_${target}${_gc_SUFFIX}" tests)
  set(options TEST_LIST ${tests})
  if (_gc_SUFFIX)
    list(APPEND options TEST_SUFFIX ${_gc_SUFFIX})
  endif ()
  set(properties TIMEOUT ${_gc_TIMEOUT})
  if (_gc_LABEL)
    list(APPEND properties LABELS ${_gc_LABEL})
  endif ()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 ${options} PROPERTIES ${properties})

  set(modification "")
  if (_gc_HEADLESS)
    set(modification "${_gc_headless}")
  elseif (_gc_THREADED)
    set(modification "DISPLAY=unset:;LP_NUM_THREADS=unset:")
  endif ()
  if (_gc_ENVIRONMENT OR modification)
    string(APPEND _gc_environment_script
      "foreach (_gc_test IN LISTS ${tests})\n"
      "  set_tests_properties(\"\${_gc_test}\" PROPERTIES\n"
      "    ENVIRONMENT \"${_gc_ENVIRONMENT}\" ENVIRONMENT_MODIFICATION \"${modification}\")\n"
      "endforeach ()\n")
    set(_gc_environment_script "${_gc_environment_script}" PARENT_SCOPE)
  endif ()
endfunction()

# _gc_write_test_environment(): the environments of the current folder's discovered tests, read by
# ctest after them (call once, at the end of a folder that calls _gc_discover_tests).
function(_gc_write_test_environment)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/GlobalCubeTestEnvironment.cmake"
    "${_gc_environment_script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
    "${CMAKE_CURRENT_BINARY_DIR}/GlobalCubeTestEnvironment.cmake")
endfunction()

# The C++ tests beside each module, then the tests of the whole (physics on either backend).
add_subdirectory("${CMAKE_SOURCE_DIR}/Core/Testing/Cxx" Core)
add_subdirectory("${CMAKE_SOURCE_DIR}/Filters/Testing/Cxx" Filters)
add_subdirectory("${CMAKE_SOURCE_DIR}/Rendering/Testing/Cxx" Rendering)
add_subdirectory("${CMAKE_SOURCE_DIR}/Backends/OpenGL/Testing/Cxx" BackendOpenGL)
add_subdirectory(Cxx)
add_subdirectory(CommandLine)
add_subdirectory(Python)
add_subdirectory(ParaView)
add_subdirectory(Fuzz)

# The repository is self-contained: no tracked file refers to a folder beside the checkout or to a
# design brief that is not in it (a user's clone has neither). git grep exits 1 when nothing
# matches: that alone passes (0 lists the matches, 2 is an error).
find_package(Git QUIET)
if (GIT_FOUND AND EXISTS "${CMAKE_SOURCE_DIR}/.git")
  add_test(NAME Repository.SelfContained
    COMMAND bash -c "'${GIT_EXECUTABLE}' -C '${CMAKE_SOURCE_DIR}' grep -n -I -e '[.][.]/shared' -e 'DESIGN[.]md' -- . ':!Testing/CMakeLists.txt'; test $? -eq 1")
endif ()
