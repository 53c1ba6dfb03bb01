#!/bin/sh
# Re-makes the docs' pictures (docs/gallery, docs/*.png) with build/bin/curviflow-render on
# ../shared/data and the synthetic delta wing: each command below is the one docs/gallery.md
# shows. Run from the repository root
# after a build; needs a display or xvfb-run.
set -e
D=../shared/data
R="build/bin/curviflow-render"
[ -n "$DISPLAY" ] || R="xvfb-run -a -s '-screen 0 1024x768x24' $R"
T=$(mktemp -d)
run() { # name, options...
  name=$1; shift
  mkdir -p "$T/$(dirname "$name")"
  eval "$R $* --out $T/$name" > "$T/$name.log" 2>&1 || { cat "$T/$name.log"; exit 1; }
  cp "$T/$name/curviflow.png" "docs/$name.png"
  grep -E "texture size|timings" "$T/$name/render-report.txt" | sed "s|^|$name: |"
}
BF="--xyz $D/bluntfin/bluntfinxyz.bin --q $D/bluntfin/bluntfinq.bin"
CO="--xyz $D/combustor/combxyz.bin --q $D/combustor/combq.bin"
LP="--xyz $D/lox_post/postxyz.bin --q $D/lox_post/postq.bin"
MB="--xyz $D/bluntfin_multiblock/multi-bin.xyz --q $D/bluntfin_multiblock/multi-bin.q"
run curviflow-demo
run demo-semi-lagrangian --scheme semilagrangian
run demo-level-set-box --dye-box 2 10 0 6 0 8
run gallery/bluntfin-default $BF
run gallery/bluntfin-rake $BF --rake -2 0.05 0.15 -2 3 0.15 --seeds 11 --dye-radius 1.5
run gallery/combustor-default $CO
run gallery/combustor-inlet $CO --dye-box 0 3 0 32 0 24 --steps 200 --walls none
run gallery/combustor-focus-q $CO --focus q --seed-everywhere
run gallery/loxpost-default $LP
run gallery/loxpost-wake $LP --dye-box 3 12 0 75 1 36 --steps 200 --elevation 50 --focal-point 0 0 1 --zoom 4
run gallery/twoblock-default $MB
run gallery/twoblock-rake $MB --rake -6 3 0.3 6 3 0.3
# The synthetic delta wing (graded 1e4 : 1, a singular apex line), written by the Python package.
DW="$T/delta-wing.vts"
PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 -c "
from curviflow import vtkCurvilinearFlowSource
from vtkmodules.vtkIOXML import vtkXMLStructuredGridWriter
s = vtkCurvilinearFlowSource(); s.SetCaseToDeltaWingVortex(); s.SetDimensions(37, 65, 65)
w = vtkXMLStructuredGridWriter(); w.SetInputConnection(s.GetOutputPort()); w.SetFileName('$DW')
w.SetDataModeToBinary(); raise SystemExit(0 if w.Write() else 1)"
run gallery/deltawing-default --vts "$DW"
run gallery/deltawing-rake --vts "$DW" --rake 0.15 0.021 -0.07 0.15 0.021 0.07 --seeds 40
rm -rf "$T"
