#!/usr/bin/env bash
# Builds the libraries and their C++ test suites with AddressSanitizer and
# UndefinedBehaviorSanitizer (CURVIFLOW_SANITIZE, Python wrapping off: Debian's python3 is not
# built with ASan) in build-sanitize/ and runs them; any ASan or UBSan report fails the test
# that produced it. Leak detection: on for the Filters tests (no OpenGL); off for the
# Rendering tests, whose leak reports come from Mesa's llvmpipe and X allocations that LSan
# cannot unwind (libraries without frame pointers; slow unwinding takes minutes per test) and
# so cannot be told from the project's: the project's own GPU objects are checked for leaks
# by TestGPUContext (DeleteEvent observers) and TestSliceMapperAnimation (host memory over
# 200 frames; the 1,000-frame TestAnimationSoak, label CurviFlow::Soak, runs only in the
# README's test command). Called by .ci/run after the README's test command.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CURVIFLOW_SANITIZE_DIR:-$here/build-sanitize}"
mkdir -p "$build"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCURVIFLOW_SANITIZE=ON \
  -DCURVIFLOW_WRAP_PYTHON=OFF >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)" --target CurviFlowFiltersCxxTests CurviFlowRenderingCxxTests \
  CurviFlowRenderingImageTests
cd "$build"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ASAN_OPTIONS="detect_leaks=1" ctest --output-on-failure -j "$(nproc)" -L "CurviFlow::Filters"
rendering=(env ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j "$(nproc)" -L "CurviFlow::Rendering"
  -LE "CurviFlow::Soak")
if [ -n "${DISPLAY:-}" ]; then
  "${rendering[@]}"
else
  xvfb-run -a -s "-screen 0 1024x768x24" "${rendering[@]}"
fi
