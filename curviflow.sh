#!/usr/bin/env bash
# CurviFlow's two commands (see README.md):
#   ./curviflow.sh demo [ARGS...]  set up, build, and run the main job, curviflow-render
#                                  (embedded default case without ARGS; see --help)
#   ./curviflow.sh test            set up, build, and run the whole test suite through ctest
# Both install missing Debian packages and (re)build incrementally; they are idempotent.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${CURVIFLOW_BUILD_DIR:-$here/build}"
packages=(cmake make g++ libvtk9-dev python3-vtk9 libglm-dev libx11-dev
  xvfb xauth libgl1-mesa-dri python3-matplotlib)

install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "curviflow: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build_project() {
  mkdir -p "$build"
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  cmake --build "$build" -j "$(nproc)"
}

# Run "$@" with an X display when VTK needs one (Debian's VTK is X-only); VTK builds with
# OSMesa or EGL need nothing extra.
with_display() {
  if [ -n "${DISPLAY:-}" ] || grep -qE "^#define VTK_OPENGL_HAS_(OSMESA|EGL)" \
      /usr/include/vtk-9.1/vtkRenderingOpenGLConfigure.h 2>/dev/null; then
    "$@"
  else
    xvfb-run -a -s "-screen 0 1024x768x24" "$@"
  fi
}

cmd="${1:-}"
shift || true
case "$cmd" in
  demo)
    install_packages
    build_project
    cd "$here"
    with_display "$build/bin/curviflow-render" "$@"
    ;;
  test)
    install_packages
    build_project
    cd "$build"
    with_display ctest --output-on-failure -j "$(nproc)"
    ;;
  *)
    echo "usage: $0 demo [ARGS...] | test" >&2
    exit 2
    ;;
esac
