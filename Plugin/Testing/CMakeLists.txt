# The plugin in pvpython, pvbatch and pvbatch under MPI (2 ranks): the filters and the
# representation on the blunt fin.
find_program(CURVIFLOW_PVPYTHON pvpython)
find_program(CURVIFLOW_PVBATCH pvbatch)
find_program(CURVIFLOW_MPIEXEC NAMES mpiexec mpirun)
find_program(CURVIFLOW_PARAVIEW_GUI paraview)
set(script "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginFilters.py")
set(representation "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginRepresentation.py")
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
if (CURVIFLOW_PVPYTHON)
  add_test(NAME CurviFlow::ParaView-pvpython-filters
    COMMAND "${CURVIFLOW_PVPYTHON}" "${script}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
      "${CURVIFLOW_DATA_DIR}")
  set_tests_properties(CurviFlow::ParaView-pvpython-filters PROPERTIES
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::ParaView")
  # The representation in a render view, against its baseline.
  add_test(NAME CurviFlow::ParaView-pvpython-representation
    COMMAND "${CURVIFLOW_PVPYTHON}" "${representation}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
      "${CURVIFLOW_DATA_DIR}" "${out}/pvpython"
      "${CMAKE_CURRENT_SOURCE_DIR}/Baselines/representation.png")
  set_tests_properties(CurviFlow::ParaView-pvpython-representation PROPERTIES
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::ParaView")
  # The README's pvpython example, as written (walls, the representation, a legend, a PNG).
  add_test(NAME CurviFlow::ParaView-pvpython-example
    COMMAND "${CURVIFLOW_PVPYTHON}" "${PROJECT_SOURCE_DIR}/Examples/Python/curviflow_paraview.py"
      --plugin "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}" --data "${CURVIFLOW_DATA_DIR}"
      --out "${out}/example/paraview-bluntfin.png")
  set_tests_properties(CurviFlow::ParaView-pvpython-example PROPERTIES
    PASS_REGULAR_EXPRESSION "wrote .*paraview-bluntfin.png" LABELS "CurviFlow::ParaView")
endif ()
if (CURVIFLOW_PVBATCH)
  add_test(NAME CurviFlow::ParaView-pvbatch-filters
    COMMAND "${CURVIFLOW_PVBATCH}" "${script}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
      "${CURVIFLOW_DATA_DIR}")
  set_tests_properties(CurviFlow::ParaView-pvbatch-filters PROPERTIES
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::ParaView")
  if (CURVIFLOW_MPIEXEC)
    add_test(NAME CurviFlow::ParaView-pvbatch-mpi-filters
      COMMAND "${CURVIFLOW_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
        "${CURVIFLOW_PVBATCH}" "${script}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
        "${CURVIFLOW_DATA_DIR}")
    set_tests_properties(CurviFlow::ParaView-pvbatch-mpi-filters PROPERTIES
      SKIP_RETURN_CODE 125 LABELS "CurviFlow::ParaView")
    # Each rank shows its piece, composited in order (no baseline: the pieces differ).
    add_test(NAME CurviFlow::ParaView-pvbatch-mpi-representation
      COMMAND "${CURVIFLOW_MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
        "${CURVIFLOW_PVBATCH}" "${representation}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
        "${CURVIFLOW_DATA_DIR}" "${out}/mpi")
    set_tests_properties(CurviFlow::ParaView-pvbatch-mpi-representation PROPERTIES
      SKIP_RETURN_CODE 125 LABELS "CurviFlow::ParaView")
  endif ()
endif ()

# The GUI: paraview runs the representation's script (its arguments from the environment) and
# exits; it returns 0 whatever the script did, so the verdict is read from its output.
if (CURVIFLOW_PARAVIEW_GUI)
  add_test(NAME CurviFlow::ParaView-gui-representation
    COMMAND "${CURVIFLOW_PARAVIEW_GUI}" "--script=${representation}" --exit)
  set_tests_properties(CurviFlow::ParaView-gui-representation PROPERTIES
    ENVIRONMENT "CURVIFLOW_PLUGIN_TEST_ARGS=${CURVIFLOW_PARAVIEW_PLUGIN_FILE}|${CURVIFLOW_DATA_DIR}|${out}/gui|${CMAKE_CURRENT_SOURCE_DIR}/Baselines/representation.png"
    PASS_REGULAR_EXPRESSION "PASS"
    FAIL_REGULAR_EXPRESSION "FAIL:;Traceback"
    SKIP_REGULAR_EXPRESSION "SKIP:"
    LABELS "CurviFlow::ParaView")
endif ()
