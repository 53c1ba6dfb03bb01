include("${PROJECT_SOURCE_DIR}/CMake/CurviFlowOutputTest.cmake")

# The plugin in pvpython, pvbatch and pvbatch under MPI (2 ranks): the filters and the
# representation on the blunt fin.
find_program(CURVIFLOW_PVPYTHON pvpython)
find_program(CURVIFLOW_PVBATCH pvbatch)
find_program(CURVIFLOW_MPIEXEC NAMES mpiexec mpirun)
find_program(CURVIFLOW_PARAVIEW_GUI paraview)
set(script "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginFilters.py")
set(representation "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginRepresentation.py")
set(wrong_data "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginWrongData.py")
set(long_session "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginLongSession.py")
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")

# CurviFlow::ParaView-NAME running ARGN; the scripts exit 125 (skipped) without the data.
function(curviflow_paraview_test name)
  add_test(NAME CurviFlow::ParaView-${name} COMMAND ${ARGN})
  set_tests_properties(CurviFlow::ParaView-${name} PROPERTIES
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::ParaView")
endfunction()

if (CURVIFLOW_PVPYTHON)
  curviflow_paraview_test(pvpython-filters
    "${CURVIFLOW_PVPYTHON}" "${script}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" "${CURVIFLOW_DATA_DIR}")
  # The representation in a render view, against its baseline.
  curviflow_paraview_test(pvpython-representation
    "${CURVIFLOW_PVPYTHON}" "${representation}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
    "${CURVIFLOW_DATA_DIR}" "${out}/pvpython"
    "${CMAKE_CURRENT_SOURCE_DIR}/Baselines/representation.png")
  # A time series (a .pvd the test writes with curviflow-series) follows the animation time:
  # forward continues, back restarts from the start.
  curviflow_paraview_test(pvpython-series
    "${CURVIFLOW_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSeries.py"
    "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" "$<TARGET_FILE:curviflow-series>" "${out}/series")
  # The plugin with data it cannot use: the representation not offered or saying why, every
  # filter's error, the CurviFlow Reader's on hostile headers, no crash (TestPluginWrongData.py).
  curviflow_add_output_test(NAME CurviFlow::ParaView-pvpython-wrong-data
    COMMAND "${CURVIFLOW_PVPYTHON}" "${wrong_data}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
      "${CURVIFLOW_DATA_DIR}"
    MATCH "PASS" FAIL "FAIL:" "Traceback" LABELS "CurviFlow::ParaView")
  # A long session: 200 property changes, 500 animated renders, 20 apply/remove cycles; no
  # OpenGL object leaked, the memory's growth bounded, no error (TestPluginLongSession.py; it
  # counts the objects with the curviflow package's vtkCurviFlowGPUContext).
  if (CURVIFLOW_PYTHON_PACKAGE_DIR)
    curviflow_add_output_test(NAME CurviFlow::ParaView-pvpython-long-session
      COMMAND "${CURVIFLOW_PVPYTHON}" "${long_session}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
      MATCH "PASS" FAIL "FAIL:" "Traceback" "ERR\\|" TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}" LABELS "CurviFlow::ParaView")
  endif ()
  # The README's pvpython example, as written (walls, the representation, a legend, a PNG).
  # It shows the blunt fin, as a user runs it (exit 1 without the file): registered where the
  # data are.
  if (EXISTS "${CURVIFLOW_DATA_DIR}/bluntfin/bluntfinxyz.bin")
    curviflow_add_output_test(NAME CurviFlow::ParaView-pvpython-example
      COMMAND "${CURVIFLOW_PVPYTHON}" "${PROJECT_SOURCE_DIR}/Examples/Python/curviflow_paraview.py"
        --plugin "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" --data "${CURVIFLOW_DATA_DIR}"
        --out "${out}/example/paraview-bluntfin.png" --backend CPU
      MATCH "wrote .*paraview-bluntfin.png" LABELS "CurviFlow::ParaView")
  endif ()
endif ()
if (CURVIFLOW_PVBATCH)
  curviflow_paraview_test(pvbatch-filters
    "${CURVIFLOW_PVBATCH}" "${script}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" "${CURVIFLOW_DATA_DIR}")
  # Four pvbatch runs at once give the lone run's picture byte for byte (the automatic texture
  # size and backend follow a rule, not timings under the load).
  find_package(Python3 COMPONENTS Interpreter)
  if (Python3_Interpreter_FOUND)
    curviflow_paraview_test(pvbatch-same-picture-under-load
      "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/TestConcurrentRuns.py"
      "${out}/same-picture" 4 picture.png -- "${CURVIFLOW_PVBATCH}"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSamePicture.py" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
      "${CURVIFLOW_DATA_DIR}" @OUT@)
    set_tests_properties(CurviFlow::ParaView-pvbatch-same-picture-under-load PROPERTIES
      TIMEOUT 600)
  endif ()
  if (CURVIFLOW_MPIEXEC)
    set(mpi "${CURVIFLOW_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2 "${CURVIFLOW_PVBATCH}")
    curviflow_paraview_test(pvbatch-mpi-filters
      ${mpi} "${script}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" "${CURVIFLOW_DATA_DIR}")
    # The representation's test on 2 ranks (the grid gathered to rank 0; no baseline).
    curviflow_paraview_test(pvbatch-mpi-representation
      ${mpi} "${representation}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" "${CURVIFLOW_DATA_DIR}"
      "${out}/mpi")
    # One process's picture on 1, 2, 3 and 4 ranks, and through an MPI pvserver
    # (TestPluginMPI.py): the 1-rank pictures are the reference of the others.
    set(mpi_script "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginMPI.py")
    set(mpi_out "${out}/mpi-images")
    foreach (ranks 1 2 3 4)
      set(reference "${mpi_out}")
      if (ranks EQUAL 1)
        set(reference "")
      endif ()
      curviflow_paraview_test(pvbatch-mpi-${ranks}-ranks
        "${CURVIFLOW_MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks} "${CURVIFLOW_PVBATCH}"
        "${mpi_script}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" "${CURVIFLOW_DATA_DIR}" "${mpi_out}"
        ${ranks} ${reference})
      set_tests_properties(CurviFlow::ParaView-pvbatch-mpi-${ranks}-ranks PROPERTIES TIMEOUT 300)
      if (ranks EQUAL 1)
        set_tests_properties(CurviFlow::ParaView-pvbatch-mpi-1-ranks PROPERTIES
          FIXTURES_SETUP curviflow-mpi-reference)
      else ()
        set_tests_properties(CurviFlow::ParaView-pvbatch-mpi-${ranks}-ranks PROPERTIES
          FIXTURES_REQUIRED curviflow-mpi-reference)
      endif ()
    endforeach ()
    # The automatic texture size and backend under MPI: 2 and 3 ranks give the one-process
    # picture byte for byte (the ranks' pieces gathered again only when their content changed).
    if (Python3_Interpreter_FOUND)
      foreach (ranks 2 3)
        curviflow_paraview_test(pvbatch-mpi-${ranks}-ranks-automatic-size
          "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/TestConcurrentRuns.py"
          "${out}/mpi-automatic-${ranks}" 1 picture.png -- "${CURVIFLOW_PVBATCH}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSamePicture.py" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
          "${CURVIFLOW_DATA_DIR}" @OUT@ --copies "${CURVIFLOW_MPIEXEC}" --allow-run-as-root
          --oversubscribe -np ${ranks} "${CURVIFLOW_PVBATCH}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSamePicture.py" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
          "${CURVIFLOW_DATA_DIR}" @OUT@)
        set_tests_properties(CurviFlow::ParaView-pvbatch-mpi-${ranks}-ranks-automatic-size
          PROPERTIES TIMEOUT 600)
      endforeach ()
    endif ()
    # A rank lost during a run (it kills itself before the render): the job ends with an
    # error within the script's deadline, no hang.
    if (Python3_Interpreter_FOUND)
      curviflow_paraview_test(pvbatch-mpi-rank-lost
        "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginMPIRankLost.py"
        "${CURVIFLOW_MPIEXEC}" 3 "${CURVIFLOW_PVBATCH}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
        "${CURVIFLOW_DATA_DIR}")
      set_tests_properties(CurviFlow::ParaView-pvbatch-mpi-rank-lost PROPERTIES TIMEOUT 120)
    endif ()
    find_program(CURVIFLOW_PVSERVER pvserver)
    if (CURVIFLOW_PVSERVER AND CURVIFLOW_PVPYTHON AND Python3_Interpreter_FOUND)
      curviflow_paraview_test(pvserver-mpi-2-ranks
        "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunWithPVServer.py"
        "${CURVIFLOW_MPIEXEC}" 2 "${CURVIFLOW_PVSERVER}" --
        "${CURVIFLOW_PVPYTHON}" "${mpi_script}" --server localhost:@PORT@
        "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" "${CURVIFLOW_DATA_DIR}" "${mpi_out}" pvserver
        "${mpi_out}")
      set_tests_properties(CurviFlow::ParaView-pvserver-mpi-2-ranks PROPERTIES TIMEOUT 300
        FIXTURES_REQUIRED curviflow-mpi-reference)
    endif ()
  endif ()
endif ()

# The GUI: paraview runs the representation's script (its arguments from the environment) and
# exits. Both its exit code (the script's sys.exit code: 1 failed, 125 skipped; ParaView 5.11)
# and its output (PASS, FAIL:, SKIP:, a Traceback) are read.
if (CURVIFLOW_PARAVIEW_GUI)
  curviflow_add_output_test(NAME CurviFlow::ParaView-gui-representation
    COMMAND "${CURVIFLOW_PARAVIEW_GUI}" "--script=${representation}" --exit
    ENVIRONMENT "CURVIFLOW_PLUGIN_TEST_ARGS=${CURVIFLOW_PARAVIEW_PLUGIN_FILE}|${CURVIFLOW_DATA_DIR}|${out}/gui|${CMAKE_CURRENT_SOURCE_DIR}/Baselines/representation.png"
    MATCH "PASS" FAIL "FAIL:" "Traceback" SKIP "SKIP:" SKIP_RETURN_CODE 125
    LABELS "CurviFlow::ParaView")
  # The time series in the GUI: the animation time drives the advection (TestPluginSeries.py).
  curviflow_add_output_test(NAME CurviFlow::ParaView-gui-series
    COMMAND "${CURVIFLOW_PARAVIEW_GUI}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestPluginSeries.py" --exit
    ENVIRONMENT "CURVIFLOW_PLUGIN_TEST_ARGS=${CURVIFLOW_PARAVIEW_PLUGIN_FILE}|$<TARGET_FILE:curviflow-series>|${out}/gui-series"
    MATCH "PASS" FAIL "FAIL:" "Traceback" SKIP "SKIP:" SKIP_RETURN_CODE 125
    TIMEOUT 300 LABELS "CurviFlow::ParaView")
  # The first click on every shared data set and the synthetic delta wing: the GUI frames the
  # body, the walls and the texture show, no blocks, the defaults are curviflow-render's
  # (Plugin/Testing/TestPluginFirstClick.py).
  curviflow_add_output_test(NAME CurviFlow::ParaView-gui-first-click
    COMMAND "${CURVIFLOW_PARAVIEW_GUI}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestPluginFirstClick.py" --exit
    ENVIRONMENT "CURVIFLOW_PLUGIN_TEST_ARGS=${CURVIFLOW_PARAVIEW_PLUGIN_FILE}|${CURVIFLOW_DATA_DIR}|${out}/gui-first-click|$<TARGET_FILE:curviflow-render>"
      # (One SMP thread: the time budget sizes for the threads it is given, and ctest runs
      # this longest test beside others; on 2 threads its 5 first clicks took 1443 s.)
      "VTK_SMP_MAX_THREADS=1"
    MATCH "PASS" FAIL "FAIL:" "Traceback" SKIP "SKIP:" SKIP_RETURN_CODE 125
    TIMEOUT 1800 LABELS "CurviFlow::ParaView")
  # The wrong data and a long session in the GUI (the apply/remove cycles 20 times).
  curviflow_add_output_test(NAME CurviFlow::ParaView-gui-wrong-data
    COMMAND "${CURVIFLOW_PARAVIEW_GUI}" "--script=${wrong_data}" --exit
    ENVIRONMENT "CURVIFLOW_PLUGIN_TEST_ARGS=${CURVIFLOW_PARAVIEW_PLUGIN_FILE}|${CURVIFLOW_DATA_DIR}"
    MATCH "PASS" FAIL "FAIL:" "Traceback" LABELS "CurviFlow::ParaView")
  if (CURVIFLOW_PYTHON_PACKAGE_DIR)
    curviflow_add_output_test(NAME CurviFlow::ParaView-gui-long-session
      COMMAND "${CURVIFLOW_PARAVIEW_GUI}" "--script=${long_session}" --exit
      ENVIRONMENT "CURVIFLOW_PLUGIN_TEST_ARGS=${CURVIFLOW_PARAVIEW_PLUGIN_FILE}|72|100|20"
        "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR}"
      MATCH "PASS" FAIL "FAIL:" "Traceback" "ERR\\|" TIMEOUT 600 LABELS "CurviFlow::ParaView")
  endif ()
  # The animation: renders that nobody asked for (the plugin's auto-start component). Without
  # them the GUI idles and the test fails by its TIMEOUT (the judge ends the GUI at 95% of it;
  # the script's own time limit needs a Python thread, which the GUI's interpreter does not
  # run while idle).
  curviflow_add_output_test(NAME CurviFlow::ParaView-gui-animation
    COMMAND "${CURVIFLOW_PARAVIEW_GUI}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestPluginAnimation.py"
    ENVIRONMENT "CURVIFLOW_PLUGIN_TEST_ARGS=${CURVIFLOW_PARAVIEW_PLUGIN_FILE}|${CURVIFLOW_DATA_DIR}|${out}/gui-animation"
    MATCH "PASS" FAIL "FAIL:" "Traceback" SKIP "SKIP:" SKIP_RETURN_CODE 125
    TIMEOUT 180
    LABELS "CurviFlow::ParaView")
endif ()
