#!/usr/bin/env bash
# CurviFlow's GPU suite (issue 30): the project's GPU-relevant figures in one run, for a person
# on a machine with a real GPU (about 8 minutes there; every benchmark has a time limit).
#
#   Benchmarks/gpu-suite.sh [--quick] [OUT_DIR]        (OUT_DIR defaults to out/gpu-suite)
#
# Contract:
# - Builds the benchmarks it runs in ${CURVIFLOW_BUILD_DIR:-<repo>/build} (configured first when
#   new: cmake -S <repo> -B <build> -DCMAKE_BUILD_TYPE=Release; then only these targets). It installs
#   nothing: without cmake or VTK, run ./curviflow.sh test first. Data: ${CURVIFLOW_DATA_DIR:-
#   <repo>/../shared/data} (the benchmarks skip the data sets that are not there).
# - Runs BenchSliceMapper (fixed at 512x512), BenchSliceStudy (the speed/accuracy trade study, in
#   its smallest honest form: the synthetic O-grid only), BenchSliceScaling, BenchGPUSlicing and
#   BenchSliceFragments (at 1024x1024), BenchTextureAdvection, BenchUnsteadyAdvection and
#   BenchBlockHalo, each under `timeout`, with an X display from xvfb-run when DISPLAY is unset
#   and VTK is X-only (the rule of curviflow.sh), each one's whole output in OUT_DIR/logs/NAME.log.
# - Writes OUT_DIR/gpu-suite.csv (benchmark,case,metric,value,unit,card,date: one row per figure,
#   plus a "status" and a "wall_s" row per benchmark) and OUT_DIR/gpu-suite.md (card, date,
#   machine, wall time per benchmark, key figures, and the issue's GPU goals, >= 60 frames/s at
#   1024x1024 for adaptive tau = 1 px and >= 10x projected tetrahedra, measured against).
# - A benchmark that fails or times out is recorded as such and the suite goes on; the exit
#   status is 1 when any failed, 2 on bad usage or when the benchmarks cannot be built.
# - --quick: smaller sizes and fewer cases, without BenchSliceMapper, to test the script (under 10
#   minutes on a 2-core VM with llvmpipe); its figures are not at the goals' 1024x1024.
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CURVIFLOW_BUILD_DIR:-$repo/build}"
data="${CURVIFLOW_DATA_DIR:-$repo/../shared/data}"
quick=0 out=""
for a in "$@"; do
  case "$a" in
    --quick) quick=1 ;;
    -h | --help) sed -n '2,24s/^# \{0,1\}//p' "$0"; exit 0 ;;
    -*) echo "usage: $0 [--quick] [OUT_DIR]" >&2; exit 2 ;;
    *) out="$a" ;;
  esac
done
out="${out:-out/gpu-suite}"
mkdir -p "$out/logs" && out="$(cd "$out" && pwd)" || exit 2
benches=(BenchSliceMapper BenchSliceStudy BenchSliceScaling BenchGPUSlicing
  BenchTextureAdvection BenchUnsteadyAdvection BenchBlockHalo BenchSliceFragments)

# --- Build the benchmarks (incremental: up to date with the sources; never installs anything).
if command -v cmake >/dev/null; then
  echo "gpu-suite: building ${benches[*]} in $build" >&2
  mkdir -p "$build"
  if { [ -f "$build/CMakeCache.txt" ] ||
    cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$out/logs/configure.log" 2>&1; } &&
    cmake --build "$build" -j"$(nproc)" --target "${benches[@]}" >"$out/logs/build.log" 2>&1; then
    :
  else
    tail -n 20 "$out/logs/configure.log" "$out/logs/build.log" >&2 2>/dev/null
    echo "gpu-suite: the build failed (logs in $out/logs); without VTK, run ./curviflow.sh test first" >&2
    exit 2
  fi
else
  for b in "${benches[@]}"; do
    [ -x "$build/bin/$b" ] || { echo "gpu-suite: no cmake and no $b: run ./curviflow.sh test first" >&2; exit 2; }
  done
fi

# --- An X display when VTK needs one: curviflow.sh's with_display rule (Debian's VTK is X-only;
# a VTK with OSMesa or EGL needs none).
vtk_config=/usr/include/paraview-5.11/vtkRenderingOpenGLConfigure.h # (CURVIFLOW_VTK as there)
[ "${CURVIFLOW_VTK:-}" = standalone ] && vtk_config=/usr/include/vtk-9.1/vtkRenderingOpenGLConfigure.h
display=() shown="DISPLAY=${DISPLAY:-} (OSMesa or EGL VTK)"
if [ -n "${DISPLAY:-}" ]; then
  shown="DISPLAY=$DISPLAY"
elif ! grep -qE "^#define VTK_OPENGL_HAS_(OSMESA|EGL)" "$vtk_config" 2>/dev/null; then
  if command -v xvfb-run >/dev/null; then
    display=(xvfb-run -a -s "-screen 0 1280x1024x24") shown="xvfb-run (DISPLAY unset, X-only VTK)"
  else
    shown="none (no DISPLAY, no xvfb-run)"
    echo "gpu-suite: DISPLAY is unset and there is no xvfb-run: the GPU rows may fail" >&2
  fi
fi
linebuf=(); command -v stdbuf >/dev/null && linebuf=(stdbuf -oL -eL) # printed rows survive a timeout

# --- The card and the OpenGL renderer (the benchmarks print none: glxinfo, else VTK's report).
date="$(date -u +%Y-%m-%dT%H:%M:%SZ)" gpu="" gl=""
command -v nvidia-smi >/dev/null && gpu="$(nvidia-smi --query-gpu=name,driver_version \
  --format=csv,noheader 2>/dev/null | head -n 1 | sed 's/, */ (driver /; s/$/)/')"
command -v glxinfo >/dev/null &&
  gl="$("${display[@]}" timeout 30 glxinfo -B 2>/dev/null | sed -n 's/^ *OpenGL renderer string: *//p')"
probe='from vtkmodules.vtkRenderingCore import vtkRenderWindow; import vtkmodules.vtkRenderingOpenGL2
w = vtkRenderWindow(); w.SetOffScreenRendering(1); w.Render()
print([l.split(":", 1)[1].strip() for l in w.ReportCapabilities().splitlines() if "renderer string" in l][0])'
for py in /usr/bin/python3 python3 pvpython; do
  [ -z "$gl" ] && command -v "$py" >/dev/null &&
    gl="$("${display[@]}" timeout 60 "$py" -c "$probe" 2>/dev/null | tail -n 1)"
done
card="${gpu:-${gl:-unknown}}"
software=0; grep -qiE "llvmpipe|softpipe|swrast|lavapipe|swr|gdi generic" <<<"$gl" && software=1
[ $software = 1 ] && [ -n "$gpu" ] && echo "gpu-suite: warning: OpenGL is $gl, not $gpu: set DISPLAY to an X server on the GPU" >&2

# --- CSV rows, and the figures kept for the summary.
csv="$out/gpu-suite.csv" keyrows="$out/logs/key-rows.md"
echo "benchmark,case,metric,value,unit,card,date" >"$csv" && : >"$keyrows"
declare -A fig status wall args
row() { # BENCHMARK CASE METRIC VALUE UNIT [key]: one figure; "key" also puts it in the summary
  local f line=""
  for f in "$1" "$2" "$3" "$4" "$5" "$card" "$date"; do
    [[ $f == *[,\"]* ]] && f="\"${f//\"/\"\"}\"" # quoted only where it must be
    line+="$f,"
  done
  echo "${line%,}" >>"$csv"
  fig["$1|$2|$3"]="$4"
  [ "${6:-}" = key ] && echo "| $1 | $2 | $3 | $4 | $5 |" >>"$keyrows"
  return 0
}
rows() { # BENCHMARK CASE METRIC:GROUP:UNIT[:FLAGS]...: rows from BASH_REMATCH (so no =~ in between);
  # FLAGS: k a key figure, z none when 0
  local b=$1 c=$2 spec m g u f v
  shift 2
  for spec in "$@"; do
    IFS=: read -r m g u f <<<"$spec"
    v="${BASH_REMATCH[$g]}"
    [[ $f == *z* && $v == 0 ]] && continue
    [[ $f == *k* ]] && f=key
    row "$b" "$c" "$m" "$v" "$u" "$f"
  done
}

# --- Each benchmark under a time limit, its status and wall time recorded.
failed=0
run() { # NAME LIMIT_S ARGS...
  local name=$1 limit=$2 t0 rc
  shift 2
  echo "gpu-suite: $name $* (limit $limit s)" >&2
  t0=$(date +%s.%N)
  "${display[@]}" timeout -k 10 "$limit" "${linebuf[@]}" "$build/bin/$name" "$@" >"$out/logs/$name.log" 2>&1
  rc=$?
  wall[$name]=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  case $rc in
    0) status[$name]=ok ;;
    124 | 137) status[$name]="timed out (limit $limit s)" failed=1 ;;
    *) status[$name]="failed (exit $rc)" failed=1 ;;
  esac
  args[$name]="$*"
  row "$name" "$*" status "${status[$name]}" ""
  row "$name" "$*" wall_s "${wall[$name]}" s
  echo "gpu-suite: $name: ${status[$name]}, ${wall[$name]} s" >&2
}
lines() { grep -savE '^0x|WARN|^.\[0m$' "$out/logs/$1.log"; } # the benchmark's own lines
n='([0-9.]+)' # a number in a regular expression

empty="$out/logs/no-data" && mkdir -p "$empty" && rm -f "$out"/logs/Bench*.log # (no data sets in $empty)
if [ $quick = 1 ]; then
  W=256 study_w=64 scale_n=32 planes=128 unsteady=(--dims 41 21 7 --steps 10 --frames 10)
  texdata=$empty lim=(0 240 120 120 180 60 200 120) fragw=64
else # the limits add up to 8 minutes
  W=1024 study_w=1024 scale_n=128 planes=256 unsteady=() texdata=$data
  lim=(60 120 90 45 60 45 30 30) fragw=1024
fi
suite_t0=$(date +%s)

if [ $quick = 1 ]; then # (fixed at 512x512: about 4 minutes on llvmpipe, 2 cores)
  status[BenchSliceMapper]="skipped (--quick: it has no smaller form)"
  row BenchSliceMapper "" status "${status[BenchSliceMapper]}" ""
else
  run BenchSliceMapper "${lim[0]}" "$data"
fi
scene=""
while IFS= read -r l; do
  if [[ $l =~ ^CurviFlow\ benchmark:\ frame\ time\ at\ 512x512,\ (.*),\ median ]]; then
    scene="${BASH_REMATCH[1]}"
  elif [[ $l =~ ^\ \ dye\ release,\ (.*[^ ])\ +$n\ s/frame\ with\ empty-space\ skipping\ \(([0-9]+)\ cells\ skipped,\ ([0-9]+)\ triangles\),\ +$n\ without\ \(([0-9]+)\):\ +$n ]]; then
    rows BenchSliceMapper "dye release, ${BASH_REMATCH[1]}, 512x512" frame_s_skipping:2:s:k \
      cells_skipped:3:cells triangles:4:triangles frame_s_no_skipping:5:s skipping_speedup:7:x
  elif [[ $l =~ ^\ \ (ProjectedTetrahedra\ \(VTK\))\ +$n\ s/frame\ +\(tetrahedralized:\ ([0-9]+) ]]; then
    rows BenchSliceMapper "${BASH_REMATCH[1]}, 512x512" frame_s:2:s:k tetrahedra:3:tetrahedra
  elif [[ $l =~ ^\ \ (.*[^ ])\ +$n\ s/frame\ +([0-9]+)\ triangles\ +\(CPU\ slice\ geometry\ $n ]]; then
    rows BenchSliceMapper "${BASH_REMATCH[1]}, 512x512" frame_s:2:s:k triangles:3:triangles cpu_geometry_s:4:s
  elif [[ $l =~ ^\ \ (.*[^ ])\ +${n}x\ the\ projected-tetrahedra\ frame\ time ]]; then
    rows BenchSliceMapper "${BASH_REMATCH[1]}, 512x512" time_vs_projected_tetrahedra:2:"x PT's frame time"
  fi
done < <(lines BenchSliceMapper)

# The slice program's snippets (pre-integration, shading, 8-bit blending) against the floor.
run BenchSliceFragments "${lim[7]}" "$data" "$fragw"
while IFS= read -r l; do
  if [[ $l =~ ^\ \ (dense\ noise|sparse\ spots)\ +(PerCell|Clustered\ 4x4x4|Adaptive\ tau\ 1\ px)\ +(.*[^ ])\ +$n\ s/frame\ +([0-9]+)\ triangles ]]; then
    rows BenchSliceFragments "${BASH_REMATCH[1]}, ${BASH_REMATCH[2]}, ${BASH_REMATCH[3]}, ${fragw}x${fragw}" \
      frame_s:4:s triangles:5:triangles
  elif [[ $l =~ ^\ \ (dense\ noise|sparse\ spots)\ +(Physical\ floor.*[^ ]|the\ window\ with\ nothing\ to\ draw)\ +$n\ s/frame ]]; then
    rows BenchSliceFragments "${BASH_REMATCH[1]}, ${BASH_REMATCH[2]}, ${fragw}x${fragw}" frame_s:3:s
  fi
done < <(lines BenchSliceFragments)

# The trade study on the synthetic O-grid alone (an empty DATA_DIR): its study.csv converted.
rm -f "$out/study/study.csv"
run BenchSliceStudy "${lim[1]}" "$empty" "$out/study" "$study_w"
[ "${status[BenchSliceStudy]}" = ok ] && [ -f "$out/study/study.csv" ] &&
  while IFS= read -r l; do
    [[ $l =~ ^([^,]*),([^,]*),\"([^\"]*)\",([^,]*),([^,]*),([^,]*),([^,]*),([^,]*),([^,]*)$ ]] || continue
    m="${BASH_REMATCH[3]}" c="${BASH_REMATCH[1]}, ${BASH_REMATCH[2]}, ${BASH_REMATCH[3]}, ${study_w}x${study_w}"
    case "$m" in "Adaptive tau 1 px" | PerCell | "Clustered 4x4x4" | Projected* | Physical*) k=k ;; *) k="" ;; esac
    rows BenchSliceStudy "$c" frame_s:4:s:$k triangles:5:triangles:z
    [[ $m == Reference* || ${BASH_REMATCH[6]} == -* ]] && continue # (no picture error)
    rows BenchSliceStudy "$c" rmse:6:"8-bit levels":$k max_error:7:"8-bit levels" psnr:8:dB \
      share_over_2_levels:9:"share of pixels"
  done <"$out/study/study.csv"

# The scaling over grid sizes: its printed rows (kept when it runs out of time).
run BenchSliceScaling "${lim[2]}" "$out/scaling" "$W" "$scale_n"
while IFS= read -r l; do
  [[ $l =~ ^\ *([0-9]+)\^3\ (.*[^ ])\ +first\ +$n\ s\ +median\ +$n\ s\ +geometry\ +$n\ s\ +([0-9]+)\ triangles\ +([0-9]+)\ clusters ]] || continue
  k=""; [[ ${BASH_REMATCH[2]} == Adaptive* || ${BASH_REMATCH[2]} == Projected* ]] && k=k
  rows BenchSliceScaling "${BASH_REMATCH[1]}^3 cells, ${BASH_REMATCH[2]}, ${W}x${W}" first_frame_s:3:s \
    frame_s:4:s:$k cpu_geometry_s:5:s triangles:6:triangles:z clusters:7:clusters:z
done < <(lines BenchSliceScaling)

run BenchGPUSlicing "${lim[3]}" "$data" "$W" "$planes"
while IFS= read -r l; do
  [[ $l =~ ^(.*[^ ])\ +(per\ cell|clusters\ 4x4x4):\ CPU\ slicing\ $n\ s/frame\ \(CPU\ $n\ s,\ ([0-9]+)\ triangles\)\;\ vertex-program\ slicing\ $n\ s/frame\ \(CPU\ $n\ s,\ ([0-9]+)\ strips\):\ ${n}x\;\ pictures:\ max\ ([0-9]+) ]] || continue
  rows BenchGPUSlicing "${BASH_REMATCH[1]}, ${BASH_REMATCH[2]}, ${W}x${W}, $planes planes" \
    cpu_slicing_frame_s:3:s:k cpu_slicing_cpu_s:4:s cpu_slicing_triangles:5:triangles \
    vertex_program_frame_s:6:s:k vertex_program_cpu_s:7:s vertex_program_strips:8:strips \
    cpu_over_vertex_program_time:9:x picture_max_difference:10:"8-bit levels"
done < <(lines BenchGPUSlicing)

run BenchTextureAdvection "${lim[4]}" "$texdata"
c="" && while IFS= read -r l; do
  if [[ $l =~ ^([^\ ].*):\ ([0-9]+\ x\ [0-9]+\ x\ [0-9]+)\ texels ]]; then
    c="${BASH_REMATCH[1]}, ${BASH_REMATCH[2]}"
  elif [[ -n $c && $l =~ ^\ \ (.*[^ ])\ +([0-9.e+-]+)\ voxel-steps/s ]]; then
    k=""; [[ ${BASH_REMATCH[1]} == *copy* || ${BASH_REMATCH[1]} == *"exact"*", RK4" ]] && k=k
    rows BenchTextureAdvection "$c, ${BASH_REMATCH[1]}" throughput:2:voxel-steps/s:$k
  fi
done < <(lines BenchTextureAdvection)

run BenchUnsteadyAdvection "${lim[5]}" "${unsteady[@]}"
g="" && while IFS= read -r l; do
  if [[ $l =~ ^new\ time\ step,\ (.*)\ nodes ]]; then
    g="${BASH_REMATCH[1]} nodes"
  elif [[ $l =~ vtkCToCSpaceResample\ first\ execution\ $n\ s,\ a\ new\ step\ $n ]]; then
    rows BenchUnsteadyAdvection "$g, vtkCToCSpaceResample" first_execution_s:1:s new_step_s:2:s
  elif [[ $l =~ vtkResampleToImage\ on\ the\ same\ step\ $n ]]; then
    rows BenchUnsteadyAdvection "$g, vtkResampleToImage" new_step_s:1:s
  elif [[ $l =~ ^advection\ on\ the\ ([A-Z]+)\ \(ran\ on\ the\ ([A-Z]+)\):\ steady\ $n\ steps/s,\ unsteady\ $n ]]; then
    rows BenchUnsteadyAdvection "$g, advection on the ${BASH_REMATCH[1]} (ran on the ${BASH_REMATCH[2]})" \
      steady:3:steps/s:k unsteady:4:steps/s:k
  elif [[ $l =~ ^series\ of\ ([0-9]+)\ stored\ steps,\ a\ frame\ per\ step,\ on\ the\ ([A-Z]+):\ $n ]]; then
    rows BenchUnsteadyAdvection "$g, series of ${BASH_REMATCH[1]} steps on the ${BASH_REMATCH[2]}" frame_s:3:s:k
  fi
done < <(lines BenchUnsteadyAdvection)

run BenchBlockHalo "${lim[6]}"
while IFS= read -r l; do
  if [[ $l =~ ^1\ block\ +resample\ +$n\ s\ +advection\ +$n\ s ]]; then
    rows BenchBlockHalo "1 block, CPU" resample_s:1:s advection_s:2:s:k
  elif [[ $l =~ ^1\ block\ +GPU\ advection\ +$n\ s ]]; then
    rows BenchBlockHalo "1 block, GPU" advection_s:1:s:k
  elif [[ $l =~ ^([0-9]+)\ blocks\ +resample\ +$n\ s.*advection\ as\ one\ field\ +$n\ s.*alone\ +$n\ s ]]; then
    rows BenchBlockHalo "${BASH_REMATCH[1]} blocks, CPU" resample_s:2:s advection_one_field_s:3:s \
      advection_alone_s:4:s
  elif [[ $l =~ ^([0-9]+)\ blocks\ +GPU\ advection\ as\ one\ field\ +$n\ s.*alone\ +$n\ s ]]; then
    rows BenchBlockHalo "${BASH_REMATCH[1]} blocks, GPU" advection_one_field_s:2:s:k advection_alone_s:3:s
  fi
done < <(lines BenchBlockHalo)
suite_s=$(($(date +%s) - suite_t0))

# --- The summary.
goal() { # WHERE ADAPTIVE_S [PT_S]: the goals' rows where the figures are there
  [ -n "$2" ] || return 0
  awk -v w="$1" -v a="$2" -v p="${3:-}" 'BEGIN {
    if (a <= 0) { printf "| %s s: below the printed resolution | ≥ 60 frames/s | **met** | %s |\n", a, w; exit }
    printf "| %.1f frames/s (%.4f s) | ≥ 60 frames/s | %s | %s |\n", 1 / a, a, (1 / a >= 60 ? "**met**" : "not met"), w
    if (p != "") printf "| %.2f× projected tetrahedra (%.4f s against %.4f s) | ≥ 10× | %s | %s |\n",
      p / a, a, p, (p / a >= 10 ? "**met**" : "not met"), w }'
}
ft() { echo "${fig[$1|frame_s]:-}"; } # a frame time kept from the CSV rows
{
  printf '# CurviFlow GPU suite%s\n\n' "$([ $quick = 1 ] && echo " (--quick)")"
  echo "- Card: ${gpu:-no nvidia-smi}; OpenGL renderer: ${gl:-unknown}"
  echo "- Date: $date; the benchmarks took $suite_s s in all"
  echo "- Machine: $(hostname), $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -n 1)," \
    "$(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo)," \
    "$(sed -n 's/^PRETTY_NAME="\(.*\)"/\1/p' /etc/os-release 2>/dev/null)"
  echo "- Build: $build; data: $data; display: $shown"
  [ $software = 1 ] && echo "- **The OpenGL renderer is a software rasteriser**: the \"GPU\" figures ran on the" \
    "CPU's cores.$([ -n "$gpu" ] && echo " The GPU went unused: set DISPLAY to an X server on it, or use a VTK with EGL.")"
  printf '\n## Benchmarks\n\n| benchmark | arguments | status | wall (s) |\n|---|---|---|---|\n'
  for b in "${benches[@]}"; do echo "| $b | ${args[$b]:-} | ${status[$b]:-not run} | ${wall[$b]:-} |"; done
  echo
  m=", here on the ${scene:-scene it chose}" && [ $quick = 1 ] && m=", but not in --quick"
  echo "Logs: logs/NAME.log. BenchSliceMapper is fixed at 512x512 (it takes no size): it runs as it is$m."
  echo "BenchSliceStudy (study/) ran on the synthetic O-grid only (DATA_DIR an empty folder: its smallest"
  echo "honest run) at ${study_w}x${study_w}. BenchSliceScaling (scaling/): up to ${scale_n}^3 cells."
  printf "\n## The issue's GPU goals\n\n| measured | goal | | where |\n|---|---|---|---|\n"
  s="synthetic O-grid" r="${study_w}x${study_w}"
  for t in "dense noise" "sparse spots"; do
    goal "BenchSliceStudy, $s, $t, $r" "$(ft "BenchSliceStudy|$s, $t, Adaptive tau 1 px, $r")" \
      "$(ft "BenchSliceStudy|$s, $t, ProjectedTetrahedra (VTK), $r")"
  done
  for ((i = 16; i <= scale_n; i *= 2)); do
    goal "BenchSliceScaling, $i³ cells, ${W}x${W}" "$(ft "BenchSliceScaling|$i^3 cells, Adaptive tau 1 px, ${W}x${W}")" \
      "$(ft "BenchSliceScaling|$i^3 cells, ProjectedTetrahedra (VTK), ${W}x${W}")"
  done
  goal "BenchSliceMapper, 512x512 (its fixed size)" "$(ft "BenchSliceMapper|Adaptive tau 1 px, 512x512")" \
    "$(ft "BenchSliceMapper|ProjectedTetrahedra (VTK), 512x512")"
  goal "BenchSliceMapper, dye release with skipping, 512x512" \
    "${fig[BenchSliceMapper|dye release, Adaptive tau 1 px, 512x512|frame_s_skipping]:-}" \
    "$(ft "BenchSliceMapper|ProjectedTetrahedra (VTK), 512x512")"
  echo
  echo "The goals are at 1024x1024$([ $quick = 1 ] && echo "; this --quick run is smaller and does not measure them")."
  [ $software = 1 ] && echo "On a software rasteriser they are not expected to be met; the run shows the paths work."
  printf '\n## Key figures (all of them: gpu-suite.csv)\n\n| benchmark | case | metric | value | unit |\n|---|---|---|---|---|\n'
  cat "$keyrows"
  notes="$(grep -ahE "skipped(:|$)" "$out"/logs/Bench*.log | sort -u | sed 's/^ */- /')"
  [ -n "$notes" ] && printf '\nWhat the benchmarks skipped:\n\n%s\n' "$notes"
} >"$out/gpu-suite.md"
rm -f "$keyrows"
echo "gpu-suite: wrote $csv and $out/gpu-suite.md ($suite_s s)" >&2
exit $failed
