# The `globalcube` Python package: the wrapped modules (vtkGlobalCubeFilters, vtkGlobalCubeRendering,
# vtkGlobalCubeBackendOpenGL) and an __init__ that imports their classes, so that
# `from globalcube import vtkGlobalCubeRadiosity` works. Importing the backend's module registers
# its object-factory override (the wrapped module's autoinit).
set(GLOBALCUBE_PYTHON_DESTINATION
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where the globalcube Python package goes (relative to the prefix)")
vtk_module_wrap_python(
  MODULES             GlobalCube::Filters GlobalCube::Rendering GlobalCube::BackendOpenGL
  TARGET              GlobalCube::Python
  PYTHON_PACKAGE      globalcube
  MODULE_DESTINATION  "${GLOBALCUBE_PYTHON_DESTINATION}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF
  INSTALL_EXPORT      GlobalCubePython)
# The module sits in lib/pythonX.Y/dist-packages/globalcube: the library is three levels up.
foreach (module IN ITEMS Filters Rendering BackendOpenGL)
  set_property(TARGET vtkGlobalCube${module}Python PROPERTY INSTALL_RPATH "$ORIGIN/../../..")
endforeach ()
set(GLOBALCUBE_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/${GLOBALCUBE_PYTHON_DESTINATION}"
  CACHE INTERNAL "The build tree's directory holding the globalcube package")
configure_file(globalcube/__init__.py
  "${GLOBALCUBE_PYTHON_PACKAGE_DIR}/globalcube/__init__.py" COPYONLY)
install(FILES globalcube/__init__.py
  DESTINATION "${GLOBALCUBE_PYTHON_DESTINATION}/globalcube")
