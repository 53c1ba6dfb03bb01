#!/usr/bin/env bash
# Builds the libraries and their C++ test suites with AddressSanitizer and
# UndefinedBehaviorSanitizer (CURVIFLOW_SANITIZE, Python wrapping off: Debian's python3 is not
# built with ASan) in build-sanitize/ and runs them; any ASan, UBSan or LeakSanitizer report
# fails the test that produced it. Leak detection is on for both suites. The Rendering tests
# run with Utilities/Sanitizers/nodlclose.c preloaded (Mesa's driver stays mapped, so that its
# allocations stay reachable and leak stacks name their modules) and with the documented
# suppressions of Utilities/Sanitizers/lsan-suppressions.txt (X, GLX, Mesa, LLVM); the
# 1,000-frame TestAnimationSoak (label CurviFlow::Soak) and the MPI tests (label CurviFlow::MPI:
# OpenMPI under the sanitizers is not what they test) run only in the README's test command.
# Called by .ci/run after the README's test command.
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
cc -shared -fPIC -O2 -o "$build/libnodlclose.so" "$here/Utilities/Sanitizers/nodlclose.c"
# intercept_tls_get_addr=0: with ParaView's VTK, LeakSanitizer's thread scan read a bogus
# dynamic-TLS range of a dlopen'ed library and crashed ("Tracer caught signal 11") at the exit
# of TestGPUTextureAdvection and TestReferenceRenderer; without tracking dynamic TLS it does not.
rendering=(env LD_PRELOAD="$build/libnodlclose.so"
  ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0:intercept_tls_get_addr=0
  LSAN_OPTIONS="suppressions=$here/Utilities/Sanitizers/lsan-suppressions.txt:print_suppressions=0"
  ctest --output-on-failure -j "$(nproc)" -L "CurviFlow::Rendering" -LE "CurviFlow::Soak|CurviFlow::MPI")
if [ -n "${DISPLAY:-}" ]; then
  "${rendering[@]}"
else
  xvfb-run -a -s "-screen 0 1024x768x24" "${rendering[@]}"
fi
