# The `globalcube` Python package: the wrapped module (vtkGlobalCube) and an __init__ that
# imports its classes, so that `from globalcube import vtkGlobalCubeRadiosity` works.
set(GLOBALCUBE_PYTHON_DESTINATION
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the globalcube Python package goes (relative to the prefix)")
vtk_module_wrap_python(
  MODULES             GlobalCube::GlobalCube
  TARGET              GlobalCube::Python
  PYTHON_PACKAGE      globalcube
  MODULE_DESTINATION  "${GLOBALCUBE_PYTHON_DESTINATION}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF
  INSTALL_EXPORT      GlobalCubePython)
# The module sits in lib/pythonX.Y/dist-packages/globalcube: the library is three levels up.
set_property(TARGET vtkGlobalCubePython PROPERTY INSTALL_RPATH "$ORIGIN/../../..")
set(GLOBALCUBE_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/${GLOBALCUBE_PYTHON_DESTINATION}"
  CACHE INTERNAL "The build tree's directory holding the globalcube package")
configure_file(globalcube/__init__.py
  "${GLOBALCUBE_PYTHON_PACKAGE_DIR}/globalcube/__init__.py" COPYONLY)
install(FILES globalcube/__init__.py
  DESTINATION "${GLOBALCUBE_PYTHON_DESTINATION}/globalcube")
