#!/bin/sh
# Rendering processes that start while another one exits, under one X server that resets
# when its last client leaves (xvfb-run without -noreset): each holds its own connection from
# its start (vtkCurviFlowGPUContext::HoldDisplay) and retries while the server resets, so
# none is refused (VTK's X window aborts a refused process). Two loops of short rendering
# tests run side by side, their exits and starts overlapping.
# Usage: TestDisplayReset.sh XVFB_RUN RENDERING_TEST_DRIVER
set -u
xvfb_run=$1
driver=$2
runs=12
# shellcheck disable=SC2016
"$xvfb_run" -a -s "-screen 0 640x480x24" sh -c '
  driver=$1; runs=$2; failed=0
  loop() { i=0; while [ $i -lt "$runs" ]; do
    "$driver" TestGPUContext >/dev/null 2>&1 || echo failed; i=$((i + 1)); done; }
  loop > loop-a.$$ & a=$!
  loop > loop-b.$$ & b=$!
  wait $a; wait $b
  failed=$(cat loop-a.$$ loop-b.$$ | wc -l); rm -f loop-a.$$ loop-b.$$
  echo "$failed of $((2 * runs)) rendering processes failed"
  [ "$failed" -eq 0 ]' sh "$driver" "$runs"
