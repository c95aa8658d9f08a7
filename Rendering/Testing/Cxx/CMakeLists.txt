# The headless window, and the regression images of the pictures (vtkTesting, threshold 10): a
# failing run leaves the image and its difference from the baseline in Testing/Temporary of the
# build tree.
_gc_add_gtest(TestOffscreenWindow LIBRARIES GlobalCube::Rendering VTK::CommonCore
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS TestOffscreenWindow MODULES VTK::RenderingOpenGL2)
_gc_discover_tests(TestOffscreenWindow TIMEOUT 900 LABEL opengl HEADLESS)
_gc_write_test_environment()

add_executable(TestPictures TestPictures.cxx)
target_link_libraries(TestPictures PRIVATE GlobalCube::Filters GlobalCube::Rendering
  GlobalCube::BackendOpenGL VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingVolumeOpenGL2 VTK::TestingRendering
  VTK::vtksys)
vtk_module_autoinit(TARGETS TestPictures MODULES GlobalCube::Filters GlobalCube::BackendOpenGL
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingVolumeOpenGL2)
foreach (picture IN ITEMS HazeBlockRadiositySlice LoungeVolume EntranceVolume
    LoungeHierarchySlice)
  add_test(NAME RegressionImage.${picture}
    COMMAND TestPictures ${picture}
      "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/${picture}.png"
      "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set_tests_properties(RegressionImage.${picture} PROPERTIES
    TIMEOUT 300 LABELS "opengl;image" ENVIRONMENT_MODIFICATION "${_gc_headless}")
endforeach ()
