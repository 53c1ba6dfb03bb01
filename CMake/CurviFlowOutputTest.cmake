# SPDX-License-Identifier: BSD-3-Clause
include_guard(GLOBAL)

# curviflow_add_output_test(NAME <name> COMMAND <program> [<arg>...] MATCH <regex>...
#   [FAIL <regex>...] [SKIP <regex>...] [EXIT_CODE <n>] [SKIP_RETURN_CODE 125]
#   [TIMEOUT <seconds>] [WORKING_DIRECTORY <dir>] [LABELS <label>...]
#   [ENVIRONMENT <var=value>...])
#
# A test judged by its exit code and its output (ctest's own PASS_REGULAR_EXPRESSION ignores
# the exit code: a program that prints its line and then aborts passes). It passes when
# <program> is not killed by a signal, exits with EXIT_CODE (0 by default; a refusal's 1, say),
# and its output (stdout and stderr together) matches every MATCH expression and none of the
# FAIL expressions. It is skipped when the program exits 125 with SKIP_RETURN_CODE 125 given
# (without it 125 fails like any other code), or when, having exited as expected, its output
# matches a SKIP expression. The judge is CMake/CurviFlowRunAndMatch.cmake, run by
# ${CMAKE_COMMAND} -P; the expressions are CMake regular expressions, as ctest's (each one
# whole, ';' included). <program> is a target (run as its file) or a path. TIMEOUT is the
# test's, in whole seconds; the program gets 95% of it, so that the judge ends it and says so.
# WORKING_DIRECTORY, LABELS and ENVIRONMENT are the test properties. Others can be set with
# set_tests_properties afterwards, but no *_REGULAR_EXPRESSION: the judge reads the output.
function(curviflow_add_output_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg ""
    "NAME;EXIT_CODE;SKIP_RETURN_CODE;TIMEOUT;WORKING_DIRECTORY"
    "COMMAND;MATCH;FAIL;SKIP;LABELS;ENVIRONMENT")
  if (NOT arg_NAME OR NOT arg_COMMAND OR NOT arg_MATCH OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "curviflow_add_output_test: NAME, COMMAND and MATCH are needed "
      "(unparsed: ${arg_UNPARSED_ARGUMENTS})")
  endif ()
  if (DEFINED arg_SKIP_RETURN_CODE AND NOT arg_SKIP_RETURN_CODE STREQUAL "125")
    message(FATAL_ERROR "curviflow_add_output_test(${arg_NAME}): SKIP_RETURN_CODE is 125")
  endif ()
  set(options "")
  foreach (kind IN ITEMS MATCH FAIL SKIP)
    string(TOLOWER "${kind}" key)
    foreach (regex IN LISTS arg_${kind})
      string(REPLACE ";" "\\;" regex "${regex}")
      list(APPEND options "${key}=${regex}")
    endforeach ()
  endforeach ()
  set(properties "")
  if (DEFINED arg_EXIT_CODE)
    list(APPEND options "exit-code=${arg_EXIT_CODE}")
  endif ()
  if (DEFINED arg_SKIP_RETURN_CODE)
    list(APPEND options "skip-code=125")
  endif ()
  if (DEFINED arg_SKIP_RETURN_CODE OR arg_SKIP)
    # The judge's skip (CMake/CurviFlowRunAndMatch.cmake): exit 125 from CMake 3.29 on, before
    # that exit 0 after this line.
    list(APPEND properties SKIP_RETURN_CODE 125
      SKIP_REGULAR_EXPRESSION "CurviFlowRunAndMatch: SKIPPED")
  endif ()
  if (DEFINED arg_TIMEOUT)
    math(EXPR program_timeout "${arg_TIMEOUT} * 19 / 20")
    list(APPEND options "timeout=${program_timeout}")
    list(APPEND properties TIMEOUT "${arg_TIMEOUT}")
  endif ()
  list(GET arg_COMMAND 0 program)
  if (TARGET "${program}")
    # (string, not list(REMOVE_AT): that would lose the escaping of ';' in the arguments)
    string(LENGTH "${program}" length)
    string(SUBSTRING "${arg_COMMAND}" ${length} -1 arguments)
    set(arg_COMMAND "$<TARGET_FILE:${program}>${arguments}")
  endif ()
  set(directory "")
  if (DEFINED arg_WORKING_DIRECTORY)
    set(directory WORKING_DIRECTORY "${arg_WORKING_DIRECTORY}")
  endif ()
  add_test(NAME "${arg_NAME}" ${directory}
    COMMAND "${CMAKE_COMMAND}" -P "${PROJECT_SOURCE_DIR}/CMake/CurviFlowRunAndMatch.cmake"
      -- ${options} -- ${arg_COMMAND})
  if (properties)
    set_tests_properties("${arg_NAME}" PROPERTIES ${properties})
  endif ()
  # Lists, as set_tests_properties(... LABELS "a;b") reads them (one call each).
  foreach (property IN ITEMS LABELS ENVIRONMENT)
    if (arg_${property})
      string(REPLACE "\\;" ";" value "${arg_${property}}")
      set_tests_properties("${arg_NAME}" PROPERTIES ${property} "${value}")
    endif ()
  endforeach ()
endfunction()
