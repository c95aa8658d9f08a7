# The OpenGL backend against the CPU backend: one sweep, and whole solves (software renderer).
foreach (test IN ITEMS TestOpenGLSweep TestOpenGLBackend)
  _gc_add_gtest(${test} LIBRARIES GlobalCube::Core GlobalCube::Filters GlobalCube::BackendOpenGL
    VTK::CommonCore)
  vtk_module_autoinit(TARGETS ${test} MODULES GlobalCube::Filters GlobalCube::BackendOpenGL
    VTK::RenderingOpenGL2)
  _gc_discover_tests(${test} TIMEOUT 900 LABEL opengl HEADLESS)
endforeach ()
_gc_write_test_environment()
