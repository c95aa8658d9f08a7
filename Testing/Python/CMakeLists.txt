# The Python package from the system Python, headless: the import the README shows, and the
# examples, run as tests.
set(_gc_python_environment
  ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
add_test(NAME Python.Import
  COMMAND "${Python3_EXECUTABLE}" -c
    "from globalcube import vtkGlobalCubeRadiosity, vtkGlobalCubeScene, vtkGlobalCubeOffscreenWindow; print(vtkGlobalCubeRadiosity().GetClassName())")
set_tests_properties(Python.Import PROPERTIES
  PASS_REGULAR_EXPRESSION "vtkGlobalCubeRadiosity" LABELS python ${_gc_python_environment})
add_test(NAME Python.NumpySceneExample
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/examples/numpy_scene.py"
    "${CMAKE_CURRENT_BINARY_DIR}/numpy_scene")
set_tests_properties(Python.NumpySceneExample PROPERTIES
  TIMEOUT 300 LABELS python ${_gc_python_environment})
# The distributed example: a VTK Python script every rank of `mpirun -np 2` runs (mpi4py and
# vtkMPIController), each rank writing its piece.
find_program(GLOBALCUBE_MPIRUN mpirun REQUIRED)
add_test(NAME Python.DistributedExample
  COMMAND "${GLOBALCUBE_MPIRUN}" -np 2 --oversubscribe "${Python3_EXECUTABLE}"
    "${CMAKE_SOURCE_DIR}/examples/distributed.py" "${CMAKE_CURRENT_BINARY_DIR}/distributed")
set_tests_properties(Python.DistributedExample PROPERTIES
  TIMEOUT 300 LABELS "python;mpi" PASS_REGULAR_EXPRESSION "Processes: 2.*wrote .*lounge.pvti"
  ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# `cmake --install` into a fresh prefix: the command runs, the package imports and the plugin
# loads (PV_PLUGIN_PATH) from there.
find_program(GLOBALCUBE_PVPYTHON pvpython REQUIRED)
set(_gc_prefix "${CMAKE_CURRENT_BINARY_DIR}/installed")
set(_gc_installed_plugin "${_gc_prefix}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/GlobalCubePlugin")
add_test(NAME Python.InstalledPackage
  COMMAND bash -c "rm -rf '${_gc_prefix}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${_gc_prefix}' >/dev/null && '${_gc_prefix}/${CMAKE_INSTALL_BINDIR}/globalcube' scenes >/dev/null && PYTHONPATH='${_gc_prefix}/${GLOBALCUBE_PYTHON_DESTINATION}' '${Python3_EXECUTABLE}' -c 'from globalcube import vtkGlobalCubeRadiosity; print(vtkGlobalCubeRadiosity().GetClassName())' && PV_PLUGIN_PATH='${_gc_installed_plugin}' '${GLOBALCUBE_PVPYTHON}' --force-offscreen-rendering -c 'from paraview.simple import *; s = GlobalCubeScene(SceneName=\"lounge\", Size=6); s.UpdatePipeline(); print(\"installed plugin\", s.GetDataInformation().GetNumberOfPoints())'")
set_tests_properties(Python.InstalledPackage PROPERTIES
  PASS_REGULAR_EXPRESSION "vtkGlobalCubeRadiosity.*installed plugin 216" TIMEOUT 120 LABELS python
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# Bad input through the Python package: one clear error per case and empty outputs, also right
# after a good run (the cases of the C++ RadiosityFilter.BadInputGivesOneClearErrorAndNoOutput).
add_test(NAME Python.BadInput
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBadInput.py")
set_tests_properties(Python.BadInput PROPERTIES
  TIMEOUT 60 LABELS python PASS_REGULAR_EXPRESSION "bad input OK" ${_gc_python_environment})
# The ParaView panel's defaults, enumerations and ranges are the settings of Core/Settings.h.
# The measured tables of docs/benchmarks.md and docs/accuracy.md are what docs/data/*.csv give
# (scripts/benchmark-tables.py).
add_test(NAME Docs.TablesFromData
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/scripts/benchmark-tables.py" --check)
set_tests_properties(Docs.TablesFromData PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "are what docs/data gives")
add_test(NAME Python.PanelVocabulary
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPanelVocabulary.py"
    "${CMAKE_SOURCE_DIR}/Plugin/GlobalCube.xml")
set_tests_properties(Python.PanelVocabulary PROPERTIES
  TIMEOUT 60 LABELS python PASS_REGULAR_EXPRESSION "panel vocabulary OK" ${_gc_python_environment})
# The OpenGL backend in a process that holds an X/GLX context (under Xvfb, started and stopped by
# the test) against the CPU backend.
find_program(GLOBALCUBE_XVFB_RUN xvfb-run REQUIRED)
add_test(NAME Python.OpenGLBesideGLX
  COMMAND bash "${CMAKE_SOURCE_DIR}/Testing/ParaView/RunUnderXvfb.sh" "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestOpenGLBesideGLX.py")
set_tests_properties(Python.OpenGLBesideGLX PROPERTIES
  TIMEOUT 300 LABELS "python;opengl" PASS_REGULAR_EXPRESSION "OpenGL beside GLX OK"
  ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR};LP_NUM_THREADS=0")
