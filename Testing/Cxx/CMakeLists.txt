# Unit tests of the numerical core (GoogleTest only, no pipeline), physics against the references,
# and the VTK filters.
set(_gc_unit_tests
  TestCubeTables
  TestCellModel
  TestMedium
  TestMonteCarlo
  TestHaarPyramid
  TestTransportBalance)
set(_gc_physics_tests
  TestReferenceSolutions
  TestInvariants)
set(_gc_hierarchy_tests
  TestHierarchicalSolver)
set(_gc_filter_tests
  TestEffects
  TestRadiosityFilter
  TestHardCases
  TestRandomizedCases)
set(_gc_rendering_tests
  TestOffscreenWindow
  TestOpenGLSweep
  TestOpenGLBackend)

foreach (_gc_test IN LISTS _gc_unit_tests _gc_physics_tests _gc_hierarchy_tests _gc_filter_tests
    _gc_rendering_tests)
  add_executable(${_gc_test} ${_gc_test}.cxx)
  target_link_libraries(${_gc_test} PRIVATE GlobalCube::GlobalCube VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::FiltersSources VTK::ImagingCore GTest::gtest GTest::gtest_main)
  vtk_module_autoinit(TARGETS ${_gc_test} MODULES VTK::RenderingOpenGL2)
  target_compile_definitions(${_gc_test} PRIVATE
    GLOBALCUBE_REFERENCE_DIR="${GLOBALCUBE_REFERENCE_DIR}")
endforeach ()

# _gc_discover_tests(<target> TIMEOUT <s> [SUFFIX <suffix>] [LABEL <label>] [HEADLESS|THREADED]
#                    [ENVIRONMENT <VAR=value>...])
# gtest_discover_tests with an environment. gtest_discover_tests (CMake 3.25) flattens a
# list-valued property (ENVIRONMENT "A=1;B=2" became ENVIRONMENT A=1 and a stray property "B=2",
# so the randomized OpenGL test ran its default 300 cases instead of 100, with DISPLAY set where
# there was one): the environment is set after discovery instead, by a script that ctest reads
# after the discovered tests.
# HEADLESS: no DISPLAY, no X server, for everything that draws or computes with OpenGL; and Mesa's
# llvmpipe rasterizes on the calling thread (LP_NUM_THREADS=0). Its rasterizer threads cost time
# on these small grids (label opengl less the randomized cases: 218 s with them, 169 s without,
# one run each on this 2-core machine with its other core busy), and with them Mesa 22.3
# corrupted its heap in about one of 40 runs of the randomized OpenGL cases (inside
# swrast_dri.so; ASAN and valgrind find nothing in this code). THREADED: headless with
# llvmpipe's default threads (the .OpenGLThreads cases under label long).
set(_gc_headless "DISPLAY=unset:;LP_NUM_THREADS=set:0")
set(_gc_environment_script "")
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

foreach (_gc_test IN LISTS _gc_unit_tests _gc_filter_tests)
  _gc_discover_tests(${_gc_test} TIMEOUT 900)
endforeach ()
# The randomized cases: many more under label long, and a hundred on the OpenGL backend (again with
# llvmpipe's rasterizer threads under label long).
_gc_discover_tests(TestRandomizedCases SUFFIX .Many TIMEOUT 3600 LABEL long
  ENVIRONMENT GLOBALCUBE_RANDOM_CASES=3000)
_gc_discover_tests(TestRandomizedCases SUFFIX .OpenGL TIMEOUT 900 LABEL opengl HEADLESS
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl GLOBALCUBE_RANDOM_CASES=100)
_gc_discover_tests(TestRandomizedCases SUFFIX .OpenGLThreads TIMEOUT 900 LABEL long THREADED
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl GLOBALCUBE_RANDOM_CASES=100)
# The hierarchy on both backends (issue: its convergence to the flat solve on each).
_gc_discover_tests(TestHierarchicalSolver TIMEOUT 900 LABEL physics)
_gc_discover_tests(TestHierarchicalSolver SUFFIX .OpenGL TIMEOUT 900 LABEL opengl HEADLESS
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl)
# The hard cases again on the OpenGL backend (software renderer).
_gc_discover_tests(TestHardCases SUFFIX .OpenGL TIMEOUT 900 LABEL opengl HEADLESS
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl)
foreach (_gc_test IN LISTS _gc_rendering_tests)
  _gc_discover_tests(${_gc_test} TIMEOUT 900 LABEL opengl HEADLESS)
endforeach ()
# The physics tests run on the CPU backend, and again on the OpenGL backend (software renderer,
# about 4x slower here: label "long" alone -- gtest_discover_tests passes one label -- outside the
# default suite; `ctest -L long` runs them).
foreach (_gc_test IN LISTS _gc_physics_tests)
  _gc_discover_tests(${_gc_test} TIMEOUT 900 LABEL physics)
  _gc_discover_tests(${_gc_test} SUFFIX .OpenGL TIMEOUT 3600 LABEL long HEADLESS
    ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl)
endforeach ()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/GlobalCubeTestEnvironment.cmake"
  "${_gc_environment_script}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  "${CMAKE_CURRENT_BINARY_DIR}/GlobalCubeTestEnvironment.cmake")

# The regression images (vtkTesting, threshold 10): a failing run leaves the image and its
# difference from the baseline in Testing/Temporary of the build tree.
add_executable(TestPictures TestPictures.cxx)
target_link_libraries(TestPictures PRIVATE GlobalCube::GlobalCube VTK::CommonCore
  VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::RenderingVolumeOpenGL2 VTK::TestingRendering VTK::vtksys)
vtk_module_autoinit(TARGETS TestPictures MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::RenderingVolumeOpenGL2)
foreach (_gc_picture IN ITEMS HazeBlockRadiositySlice LoungeVolume EntranceVolume
    LoungeHierarchySlice)
  add_test(NAME RegressionImage.${_gc_picture}
    COMMAND TestPictures ${_gc_picture}
      "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/${_gc_picture}.png"
      "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties(RegressionImage.${_gc_picture} PROPERTIES
    TIMEOUT 300 LABELS "opengl;image" ENVIRONMENT_MODIFICATION "${_gc_headless}")
endforeach ()
