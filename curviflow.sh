#!/usr/bin/env bash
# CurviFlow's two commands (see README.md):
#   ./curviflow.sh demo [ARGS...]  set up, build, and run the main job, curviflow-render
#                                  (embedded default case without ARGS; see --help)
#   ./curviflow.sh test            set up, build, and run the whole test suite through ctest
# Both install missing Debian packages and (re)build incrementally; they are idempotent.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${CURVIFLOW_BUILD_DIR:-$here/build}"
# The VTK it builds on: ParaView's (default: Debian's paraview-dev and python3-paraview, which
# gives the ParaView plugin too), or Debian's standalone VTK 9.1 with CURVIFLOW_VTK=standalone
# (libvtk9-dev, python3-vtk9; no plugin). The two conflict: installing one removes the other.
vtk="${CURVIFLOW_VTK:-paraview}"
common=(cmake make g++ libglm-dev libx11-dev xvfb xauth libgl1-mesa-dri python3-matplotlib)
case "$vtk" in
  standalone)
    packages=("${common[@]}" libvtk9-dev python3-vtk9)
    vtk_config=/usr/include/vtk-9.1/vtkRenderingOpenGLConfigure.h
    ;;
  paraview)
    # paraview-dev's CMake package needs the development files of every library ParaView's
    # VTK links (Debian does not make paraview-dev depend on them).
    packages=("${common[@]}" paraview paraview-dev python3-paraview libopenmpi-dev openmpi-bin
      libglvnd-dev libopengl-dev libglx-dev libegl-dev libfreetype-dev libglew-dev libhdf5-dev
      libjpeg-dev liblz4-dev liblzma-dev libpng-dev libtiff-dev libdouble-conversion-dev
      libutfcpp-dev libexpat1-dev zlib1g-dev libxml2-dev libnetcdf-dev libtheora-dev
      libeigen3-dev libgl2ps-dev libavformat-dev libavcodec-dev libavutil-dev libswscale-dev
      libgdal-dev qtbase5-dev libqt5svg5-dev qttools5-dev libqt5x11extras5-dev
      libqt5opengl5-dev qtxmlpatterns5-dev-tools libqt5xmlpatterns5-dev qtmultimedia5-dev)
    vtk_config=/usr/include/paraview-5.11/vtkRenderingOpenGLConfigure.h
    ;;
  *)
    echo "curviflow: CURVIFLOW_VTK must be paraview or standalone, not '$vtk'" >&2
    exit 2
    ;;
esac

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
  # (CMakeLists.txt finds ParaView's package first, and with it ParaView's VTK.)
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  cmake --build "$build" -j "$(nproc)"
}

# Run "$@" with an X display when VTK needs one (Debian's VTK is X-only); VTK builds with
# OSMesa or EGL need nothing extra.
with_display() {
  if [ -n "${DISPLAY:-}" ] || grep -qE "^#define VTK_OPENGL_HAS_(OSMESA|EGL)" \
      "$vtk_config" 2>/dev/null; then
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
