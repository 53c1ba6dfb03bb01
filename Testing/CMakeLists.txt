# Tests outside the VTK module test harness: Python checks of the wrapped modules.
if (CURVIFLOW_PYTHON_PACKAGE_DIR)
  set(CURVIFLOW_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter that has Debian's vtkmodules (python3-vtk9)")
  add_test(NAME CurviFlow::Python-TestCSpaceResample
    COMMAND "${CURVIFLOW_PYTHON_EXECUTABLE}"
      "${PROJECT_SOURCE_DIR}/Filters/Testing/Python/TestCSpaceResample.py")
  set_tests_properties(CurviFlow::Python-TestCSpaceResample PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVIFLOW_PYTHON_PACKAGE_DIR};CURVIFLOW_DATA_DIR=${CURVIFLOW_DATA_DIR}"
    LABELS "CurviFlow::Python")
endif ()
