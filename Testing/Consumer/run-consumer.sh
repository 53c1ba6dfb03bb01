#!/bin/sh
# Installs the build tree into a fresh prefix, runs an installed program (its RPATH finds the
# installed libraries), and configures, builds and runs the consumer project against it.
# usage: run-consumer.sh BUILD_DIR WORK_DIR CMAKE_COMMAND
set -e
build=$1; work=$2; cmake=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"; mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }
env -u LD_LIBRARY_PATH "$work/prefix/bin/curviflow-render" --help 2> /dev/null
echo "installed curviflow-render runs"
"$cmake" -S "$here" -B "$work/consumer" -Dcurviflow_DIR="$work/prefix/lib/cmake/curviflow"
"$cmake" --build "$work/consumer"
"$work/consumer/consumer"
echo "the consumer project built and ran against the install tree"
