# The ParaView plugin in pvpython (headless: no DISPLAY, offscreen), loaded with LoadPlugin and
# through PV_PLUGIN_PATH.
find_program(GLOBALCUBE_PVPYTHON pvpython REQUIRED)
set(_gc_plugin_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/GlobalCubePlugin")
add_test(NAME ParaView.PluginMatchesVTK
  COMMAND "${GLOBALCUBE_PVPYTHON}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPlugin.py" "${_gc_plugin_dir}/GlobalCubePlugin.so")
add_test(NAME ParaView.PluginFromPluginPath
  COMMAND "${GLOBALCUBE_PVPYTHON}" --force-offscreen-rendering -c
    "from paraview.simple import *\ns = GlobalCubeScene(SceneName='wall', Size=6)\ns.UpdatePipeline()\nprint('points', s.GetDataInformation().GetNumberOfPoints())")
set_tests_properties(ParaView.PluginMatchesVTK PROPERTIES
  TIMEOUT 300 LABELS paraview PASS_REGULAR_EXPRESSION "plugin OK"
  ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
set_tests_properties(ParaView.PluginFromPluginPath PROPERTIES
  TIMEOUT 120 LABELS paraview PASS_REGULAR_EXPRESSION "points 216"
  ENVIRONMENT "PV_PLUGIN_PATH=${_gc_plugin_dir}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# A ParaView render view against its baseline: ParaView's views need an X server, so xvfb-run
# starts Xvfb for this test only and stops it after (RunUnderXvfb.sh starts it again where the
# loaded machine's Xvfb refused the connection).
find_program(GLOBALCUBE_XVFB_RUN xvfb-run REQUIRED)
add_test(NAME ParaView.RenderViewScreenshot
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/RunUnderXvfb.sh" "${GLOBALCUBE_PVPYTHON}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestRenderView.py" "${_gc_plugin_dir}/GlobalCubePlugin.so"
    "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/ParaViewLoungeSlice.png"
    "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(ParaView.RenderViewScreenshot PROPERTIES
  TIMEOUT 300 LABELS "paraview;image" PASS_REGULAR_EXPRESSION "render view OK")
# Bad input through the plugin in pvpython: one clear error per case and empty outputs, also right
# after a good run; the error watcher is Testing/Python/error_reports.py.
add_test(NAME ParaView.BadInput
  COMMAND "${GLOBALCUBE_PVPYTHON}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestBadInput.py" "${_gc_plugin_dir}/GlobalCubePlugin.so"
    "${CMAKE_CURRENT_BINARY_DIR}/BadInput")
set_tests_properties(ParaView.BadInput PROPERTIES
  TIMEOUT 60 LABELS paraview PASS_REGULAR_EXPRESSION "bad input OK"
  ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/Testing/Python"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# The array selections default to the named arrays, before and after the input has run.
add_test(NAME ParaView.ArrayDefaults
  COMMAND "${GLOBALCUBE_PVPYTHON}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestArrayDefaults.py" "${_gc_plugin_dir}/GlobalCubePlugin.so"
    "${CMAKE_CURRENT_BINARY_DIR}/ArrayDefaults")
set_tests_properties(ParaView.ArrayDefaults PROPERTIES
  TIMEOUT 120 LABELS paraview PASS_REGULAR_EXPRESSION "array defaults OK"
  ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR}"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
# The GUI itself under Xvfb (started and stopped by the test): a lounge written by the command line
# opened, the filter applied with every default, the render view against its baseline.
find_program(GLOBALCUBE_PARAVIEW paraview REQUIRED)
set(_gc_gui_dir "${CMAKE_CURRENT_BINARY_DIR}/GUIApply")
file(MAKE_DIRECTORY "${_gc_gui_dir}")
add_test(NAME ParaView.GUIApplyScene
  COMMAND "$<TARGET_FILE:globalcube>" scene lounge --size 12 -o "${_gc_gui_dir}/lounge.vti")
set_tests_properties(ParaView.GUIApplyScene PROPERTIES FIXTURES_SETUP globalcube_gui_scene
  LABELS paraview ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
add_test(NAME ParaView.GUIApplyWithDefaults
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/RunUnderXvfb.sh" -s "-screen 0 1280x1024x24"
    "${GLOBALCUBE_PARAVIEW}" --dr "--data=${_gc_gui_dir}/lounge.vti"
    "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/TestGUIApply.xml"
    "--test-baseline=${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/ParaViewGUIApply.png"
    "--test-directory=${_gc_gui_dir}" --exit)
set_tests_properties(ParaView.GUIApplyWithDefaults PROPERTIES FIXTURES_REQUIRED globalcube_gui_scene
  TIMEOUT 600 LABELS "paraview;image"
  ENVIRONMENT "PV_PLUGIN_PATH=${_gc_plugin_dir};LP_NUM_THREADS=0")
# The filter under ParaView's MPI: pvbatch on 1, 2 and 3 ranks (more ranks than cores:
# --oversubscribe; as root, Open MPI asks for the two OMPI_ALLOW_RUN_AS_ROOT variables), the
# pieces each rank writes against the serial answer, from a .vti and from a .pvti in pieces, on
# the CPU backend (Auto, on Mesa) and on OpenGL.
find_program(GLOBALCUBE_MPIRUN mpirun REQUIRED)
find_program(GLOBALCUBE_PVBATCH pvbatch REQUIRED)
foreach(_gc_case "1;lounge;16;2;Auto" "2;lounge;16;2;Auto" "3;haze-block;16;0;Auto"
    "2;haze-block;12;0;OpenGL" "3;lounge;16;2;OpenGL")
  list(GET _gc_case 0 _gc_ranks)
  list(GET _gc_case 1 _gc_scene)
  list(GET _gc_case 2 _gc_size)
  list(GET _gc_case 3 _gc_levels)
  list(GET _gc_case 4 _gc_backend)
  set(_gc_name "ParaView.ParallelPiecesEqualTheSerialAnswer.${_gc_ranks}Ranks")
  if (_gc_backend STREQUAL "OpenGL")
    set(_gc_name "${_gc_name}OpenGL")
  endif ()
  add_test(NAME "${_gc_name}"
    COMMAND "${GLOBALCUBE_MPIRUN}" -np ${_gc_ranks} --oversubscribe "${GLOBALCUBE_PVBATCH}"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelPieces.py" "${_gc_plugin_dir}/GlobalCubePlugin.so"
      "${CMAKE_CURRENT_BINARY_DIR}/ParallelPieces" ${_gc_scene} ${_gc_size} ${_gc_levels}
      ${_gc_backend})
  set_tests_properties("${_gc_name}" PROPERTIES
    TIMEOUT 300 LABELS "paraview;mpi" PASS_REGULAR_EXPRESSION "parallel pieces OK"
    ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
# The Monte Carlo reference divided among the ranks of a script every rank runs (pvbatch
# --symmetric): every rank's estimate is the serial one.
foreach(_gc_case "2;lounge;12" "3;haze-block;8")
  list(GET _gc_case 0 _gc_ranks)
  list(GET _gc_case 1 _gc_scene)
  list(GET _gc_case 2 _gc_size)
  set(_gc_name "ParaView.ParallelMonteCarloEqualsTheSerialWalk.${_gc_ranks}Ranks")
  add_test(NAME "${_gc_name}"
    COMMAND "${GLOBALCUBE_MPIRUN}" -np ${_gc_ranks} --oversubscribe "${GLOBALCUBE_PVBATCH}"
      --symmetric "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelMonteCarlo.py" ${_gc_scene} ${_gc_size}
      200000)
  set_tests_properties("${_gc_name}" PROPERTIES
    TIMEOUT 300 LABELS "paraview;mpi" PASS_REGULAR_EXPRESSION "parallel Monte Carlo OK"
    FAIL_REGULAR_EXPRESSION "Traceback|ERROR:"
    ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
# Bad input on one rank only: one clear error on every rank, no output, no hang.
foreach(_gc_ranks 2 3)
  set(_gc_name "ParaView.ParallelBadInputOnOneRankIsOneErrorOnEvery.${_gc_ranks}Ranks")
  add_test(NAME "${_gc_name}"
    COMMAND "${GLOBALCUBE_MPIRUN}" -np ${_gc_ranks} --oversubscribe "${GLOBALCUBE_PVBATCH}"
      --symmetric "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelBadInput.py")
  set_tests_properties("${_gc_name}" PROPERTIES
    TIMEOUT 120 LABELS "paraview;mpi" PASS_REGULAR_EXPRESSION "rank 0: parallel bad input OK"
    FAIL_REGULAR_EXPRESSION "FAIL:|Traceback"
    ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR}:${CMAKE_SOURCE_DIR}/Testing/Python;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
# An abort on rank 0 alone stops every rank, without a hang.
foreach(_gc_ranks 2 3)
  set(_gc_name "ParaView.ParallelAbortOnRankZeroStopsEvery.${_gc_ranks}Ranks")
  add_test(NAME "${_gc_name}"
    COMMAND "${GLOBALCUBE_MPIRUN}" -np ${_gc_ranks} --oversubscribe "${GLOBALCUBE_PVBATCH}"
      --symmetric "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelAbort.py")
  set_tests_properties("${_gc_name}" PROPERTIES
    TIMEOUT 180 LABELS "paraview;mpi" PASS_REGULAR_EXPRESSION "rank 0: parallel abort OK"
    FAIL_REGULAR_EXPRESSION "FAIL:|Traceback"
    ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR}:${CMAKE_SOURCE_DIR}/Testing/Python;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endforeach()
# Client-server: a pvserver on 2 ranks, started by the test on a free localhost port and stopped by
# it, and a pvpython client that loads the plugin there, applies the filter and fetches each rank's
# piece with its run summary: divided between the 2 ranks, converged, the serial answer.
find_program(GLOBALCUBE_PVSERVER pvserver REQUIRED)
add_test(NAME ParaView.ClientServerOnTwoRanks
  COMMAND "${GLOBALCUBE_PVPYTHON}" --force-offscreen-rendering
    "${CMAKE_CURRENT_SOURCE_DIR}/TestClientServer.py" "${GLOBALCUBE_MPIRUN}" "${GLOBALCUBE_PVSERVER}"
    "${_gc_plugin_dir}/GlobalCubePlugin.so" "${CMAKE_CURRENT_BINARY_DIR}/ClientServer")
set_tests_properties(ParaView.ClientServerOnTwoRanks PROPERTIES
  TIMEOUT 300 LABELS "paraview;mpi" PASS_REGULAR_EXPRESSION "client-server OK"
  FAIL_REGULAR_EXPRESSION "Traceback|FAIL:"
  ENVIRONMENT "PYTHONPATH=${GLOBALCUBE_PYTHON_PACKAGE_DIR};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
