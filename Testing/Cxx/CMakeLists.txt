# The solvers on either backend (the CPU, or the OpenGL one with GLOBALCUBE_TEST_BACKEND=opengl):
# physics against the references, the hierarchy, the hard and the randomized cases.
set(_gc_physics_tests
  TestReferenceSolutions
  TestInvariants)
foreach (_gc_test IN LISTS _gc_physics_tests ITEMS TestHierarchicalSolver TestHardCases
    TestRandomizedCases TestRadiosityProgress TestSmallSources TestMonteCarloAgreement
    TestMultiLevelGather)
  _gc_add_gtest(${_gc_test} LIBRARIES GlobalCube::Core GlobalCube::Filters VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
  vtk_module_autoinit(TARGETS ${_gc_test} MODULES GlobalCube::Filters GlobalCube::BackendOpenGL)
  target_link_libraries(${_gc_test} PRIVATE GlobalCube::BackendOpenGL)
endforeach ()

_gc_discover_tests(TestHardCases TIMEOUT 900)
_gc_discover_tests(TestRandomizedCases TIMEOUT 900)
# The randomized cases: many more under label long, and a hundred on the OpenGL backend (again with
# llvmpipe's rasterizer threads under label long).
_gc_discover_tests(TestRandomizedCases SUFFIX .Many TIMEOUT 3600 LABEL long
  ENVIRONMENT GLOBALCUBE_RANDOM_CASES=3000)
_gc_discover_tests(TestRandomizedCases SUFFIX .OpenGL TIMEOUT 900 LABEL opengl HEADLESS
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl GLOBALCUBE_RANDOM_CASES=100)
_gc_discover_tests(TestRandomizedCases SUFFIX .OpenGLThreads TIMEOUT 900 LABEL long THREADED
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl GLOBALCUBE_RANDOM_CASES=100)
# The hierarchy on both backends (its convergence to the flat solve on each).
_gc_discover_tests(TestHierarchicalSolver TIMEOUT 900 LABEL physics)
_gc_discover_tests(TestHierarchicalSolver SUFFIX .OpenGL TIMEOUT 900 LABEL opengl HEADLESS
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl)
# Small bright sources (the direct light) on both backends.
_gc_discover_tests(TestSmallSources TIMEOUT 900 LABEL physics)
_gc_discover_tests(TestSmallSources SUFFIX .OpenGL TIMEOUT 900 LABEL opengl HEADLESS
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl)
# The multi-level gather (CPU backend).
_gc_discover_tests(TestMultiLevelGather TIMEOUT 900 LABEL physics)
# The global cube against the Monte Carlo walk of the same medium, on both backends.
_gc_discover_tests(TestMonteCarloAgreement TIMEOUT 900 LABEL physics)
_gc_discover_tests(TestMonteCarloAgreement SUFFIX .OpenGL TIMEOUT 900 LABEL opengl HEADLESS
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl)
# The hard cases again on the OpenGL backend (software renderer).
_gc_discover_tests(TestHardCases SUFFIX .OpenGL TIMEOUT 900 LABEL opengl HEADLESS
  ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl)
# The progress the filter reports, on the CPU backend, the OpenGL one (software renderer) and Auto.
_gc_discover_tests(TestRadiosityProgress TIMEOUT 900 HEADLESS)
# The physics tests run on the CPU backend, and again on the OpenGL backend (software renderer,
# slower: label "long" alone -- gtest_discover_tests passes one label -- outside the default
# suite; `ctest -L long` runs them).
foreach (_gc_test IN LISTS _gc_physics_tests)
  _gc_discover_tests(${_gc_test} TIMEOUT 900 LABEL physics)
  _gc_discover_tests(${_gc_test} SUFFIX .OpenGL TIMEOUT 3600 LABEL long HEADLESS
    ENVIRONMENT GLOBALCUBE_TEST_BACKEND=opengl)
endforeach ()
_gc_write_test_environment()
