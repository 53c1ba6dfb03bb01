# SPDX-License-Identifier: BSD-3-Clause
# The driver of the tests judged by their output (CMake/CurviFlowOutputTest.cmake registers them):
#
#   cmake -P CurviFlowRunAndMatch.cmake -- [OPTION=VALUE]... -- PROGRAM [ARG]...
#
# runs PROGRAM with its arguments (in the current directory and environment), its output shown
# as it comes and kept, and judges the run in this order:
#   1. killed by a signal, not started, or over its time: FAIL (the signal or reason named);
#   2. exit code 125 with skip-code=125 given: SKIPPED;
#   3. any other exit code than exit-code=N's (0 by default): FAIL (the code named);
#   4. the output matches a fail=REGEX: FAIL;
#   5. the output matches a skip=REGEX: SKIPPED;
#   6. the output misses a match=REGEX: FAIL (the regular expression named);
#   7. otherwise PASS (exit 0).
# FAIL exits 1. SKIPPED exits 125 where CMake can set its exit code (3.29 and later); older
# CMake exits 0 after the line "CurviFlowRunAndMatch: SKIPPED", which the registered test's
# SKIP_REGULAR_EXPRESSION reads. The regular expressions are CMake's (the same engine as
# ctest's PASS_REGULAR_EXPRESSION), matched against stdout and stderr together.
# Options: match=REGEX (repeatable: all must match), fail=REGEX and skip=REGEX (repeatable:
# any one decides), exit-code=N (the exit code expected: a refusal's, say), skip-code=125,
# timeout=SECONDS.
cmake_minimum_required(VERSION 3.16)

set(match "")
set(fail "")
set(skip "")
set(skip_code "")
set(exit_code 0)
set(timeout "")
set(command "")
set(shown "") # the command line, for the messages
set(part 0) # 0: cmake's own arguments, 1: the options, 2: the program and its arguments
math(EXPR last "${CMAKE_ARGC} - 1")
foreach (i RANGE 0 ${last})
  set(arg "${CMAKE_ARGV${i}}")
  if (part LESS 2 AND arg STREQUAL "--")
    math(EXPR part "${part} + 1")
  elseif (part EQUAL 1)
    if (arg MATCHES "^(match|fail|skip)=(.*)$")
      string(REPLACE ";" "\\;" value "${CMAKE_MATCH_2}")
      list(APPEND ${CMAKE_MATCH_1} "${value}")
    elseif (arg MATCHES "^skip-code=([0-9]+)$")
      set(skip_code "${CMAKE_MATCH_1}")
    elseif (arg MATCHES "^exit-code=([0-9]+)$")
      set(exit_code "${CMAKE_MATCH_1}")
    elseif (arg MATCHES "^timeout=([0-9.]+)$")
      set(timeout TIMEOUT "${CMAKE_MATCH_1}")
    else ()
      message(FATAL_ERROR "CurviFlowRunAndMatch: unknown option '${arg}'")
    endif ()
  elseif (part EQUAL 2)
    string(APPEND shown " ${arg}")
    string(REPLACE ";" "\\;" arg "${arg}")
    list(APPEND command "${arg}")
  endif ()
endforeach ()
if (NOT command)
  message(FATAL_ERROR "CurviFlowRunAndMatch: no program given (after the second --)")
endif ()

set(echo "")
if (CMAKE_VERSION VERSION_GREATER_EQUAL 3.18)
  set(echo ECHO_OUTPUT_VARIABLE ECHO_ERROR_VARIABLE)
endif ()
execute_process(COMMAND ${command} ${timeout} RESULT_VARIABLE code
  OUTPUT_VARIABLE output ERROR_VARIABLE output ${echo})
if (NOT echo)
  message("${output}")
endif ()

# The verdict: FAIL, SKIPPED or PASS, and why.
string(STRIP "${shown}" shown)
set(verdict PASS)
if (NOT code MATCHES "^[0-9]+$")
  set(verdict FAIL)
  set(why "${shown}: ${code}")
elseif (code EQUAL 125 AND skip_code STREQUAL "125")
  set(verdict SKIPPED)
  set(why "the program exited 125")
elseif (NOT code EQUAL exit_code)
  set(verdict FAIL)
  set(why "${shown}: exit code ${code} (expected: ${exit_code})")
endif ()
foreach (regex IN LISTS fail)
  if (verdict STREQUAL "PASS" AND output MATCHES "${regex}")
    set(verdict FAIL)
    set(why "the output matches the failure expression '${regex}'")
  endif ()
endforeach ()
foreach (regex IN LISTS skip)
  if (verdict STREQUAL "PASS" AND output MATCHES "${regex}")
    set(verdict SKIPPED)
    set(why "the output matches the skip expression '${regex}'")
  endif ()
endforeach ()
foreach (regex IN LISTS match)
  if (verdict STREQUAL "PASS" AND NOT output MATCHES "${regex}")
    set(verdict FAIL)
    set(why "the output does not match '${regex}'")
  endif ()
endforeach ()

if (verdict STREQUAL "FAIL")
  message(FATAL_ERROR "CurviFlowRunAndMatch: FAIL: ${why}") # (exits 1)
elseif (verdict STREQUAL "SKIPPED")
  message("CurviFlowRunAndMatch: SKIPPED: ${why}")
  if (CMAKE_VERSION VERSION_GREATER_EQUAL 3.29)
    cmake_language(EXIT 125)
  endif ()
endif ()
