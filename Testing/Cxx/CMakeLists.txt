# Unit tests of the numerical core (GoogleTest only, no pipeline), physics against the references,
# and the VTK filters.
set(_gc_unit_tests
  TestCubeTables
  TestCellModel
  TestMedium
  TestMonteCarlo)
set(_gc_physics_tests
  TestReferenceSolutions
  TestInvariants)
set(_gc_filter_tests
  TestRadiosityFilter
  TestHardCases)
set(_gc_rendering_tests
  TestOffscreenWindow
  TestOpenGLSweep
  TestOpenGLBackend)

foreach (_gc_test IN LISTS _gc_unit_tests _gc_physics_tests _gc_filter_tests _gc_rendering_tests)
  add_executable(${_gc_test} ${_gc_test}.cxx)
  target_link_libraries(${_gc_test} PRIVATE GlobalCube::GlobalCube VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::FiltersSources GTest::gtest GTest::gtest_main)
  vtk_module_autoinit(TARGETS ${_gc_test} MODULES VTK::RenderingOpenGL2)
  target_compile_definitions(${_gc_test} PRIVATE
    GLOBALCUBE_REFERENCE_DIR="${GLOBALCUBE_REFERENCE_DIR}")
  gtest_discover_tests(${_gc_test} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach ()
foreach (_gc_test IN LISTS _gc_physics_tests)
  set_property(TARGET ${_gc_test} APPEND PROPERTY LABELS physics)
endforeach ()
