# The plugin in pvpython, pvbatch and pvbatch under MPI (2 ranks): the filters on the blunt fin.
find_program(CURVIFLOW_PVPYTHON pvpython)
find_program(CURVIFLOW_PVBATCH pvbatch)
find_program(CURVIFLOW_MPIEXEC NAMES mpiexec mpirun)
set(script "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginFilters.py")
if (CURVIFLOW_PVPYTHON)
  add_test(NAME CurviFlow::ParaView-pvpython-filters
    COMMAND "${CURVIFLOW_PVPYTHON}" "${script}" "${CURVIFLOW_PARAVIEW_PLUGIN_FILE}"
      "${CURVIFLOW_DATA_DIR}")
  set_tests_properties(CurviFlow::ParaView-pvpython-filters PROPERTIES
    SKIP_RETURN_CODE 125 LABELS "CurviFlow::ParaView")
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
  endif ()
endif ()
