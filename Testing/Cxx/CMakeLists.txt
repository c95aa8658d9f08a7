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

# Everything that draws or computes with OpenGL runs headless: no DISPLAY, no X server.
set(_gc_headless ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
foreach (_gc_test IN LISTS _gc_unit_tests _gc_filter_tests)
  gtest_discover_tests(${_gc_test} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach ()
# The randomized cases: many more under label long, and a hundred on the OpenGL backend.
gtest_discover_tests(TestRandomizedCases DISCOVERY_TIMEOUT 60 TEST_SUFFIX .Many
  PROPERTIES TIMEOUT 3600 LABELS long ENVIRONMENT "GLOBALCUBE_RANDOM_CASES=3000")
gtest_discover_tests(TestRandomizedCases DISCOVERY_TIMEOUT 60 TEST_SUFFIX .OpenGL
  PROPERTIES TIMEOUT 900 LABELS opengl
  ENVIRONMENT "GLOBALCUBE_TEST_BACKEND=opengl;GLOBALCUBE_RANDOM_CASES=100" ${_gc_headless})
# The hierarchy on both backends (issue: its convergence to the flat solve on each).
gtest_discover_tests(TestHierarchicalSolver DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 900 LABELS physics)
gtest_discover_tests(TestHierarchicalSolver DISCOVERY_TIMEOUT 60 TEST_SUFFIX .OpenGL
  PROPERTIES TIMEOUT 900 LABELS opengl ENVIRONMENT "GLOBALCUBE_TEST_BACKEND=opengl" ${_gc_headless})
# The hard cases again on the OpenGL backend (software renderer).
gtest_discover_tests(TestHardCases DISCOVERY_TIMEOUT 60 TEST_SUFFIX .OpenGL
  PROPERTIES TIMEOUT 900 LABELS opengl ENVIRONMENT "GLOBALCUBE_TEST_BACKEND=opengl" ${_gc_headless})
foreach (_gc_test IN LISTS _gc_rendering_tests)
  gtest_discover_tests(${_gc_test} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 900 LABELS opengl ${_gc_headless})
endforeach ()
# The physics tests run on the CPU backend, and again on the OpenGL backend (software renderer,
# about 4x slower here: label "long" alone -- gtest_discover_tests passes one label -- outside the
# default suite; `ctest -L long` runs them).
foreach (_gc_test IN LISTS _gc_physics_tests)
  gtest_discover_tests(${_gc_test} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS physics)
  gtest_discover_tests(${_gc_test} DISCOVERY_TIMEOUT 60 TEST_SUFFIX .OpenGL
    PROPERTIES TIMEOUT 3600 LABELS long
    ENVIRONMENT "GLOBALCUBE_TEST_BACKEND=opengl" ${_gc_headless})
endforeach ()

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
    TIMEOUT 300 LABELS "opengl;image" ${_gc_headless})
endforeach ()
