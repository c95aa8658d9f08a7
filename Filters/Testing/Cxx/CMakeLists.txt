# The VTK filters on their own: properties, outputs, errors, abort; on the CPU backend alone (no
# accelerated backend is linked).
_gc_add_gtest(TestRadiosityFilter LIBRARIES GlobalCube::Filters VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersSources VTK::ImagingCore)
_gc_discover_tests(TestRadiosityFilter TIMEOUT 900)
_gc_write_test_environment()
