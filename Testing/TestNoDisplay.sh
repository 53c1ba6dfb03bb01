#!/bin/sh
# curviflow-render without any display: a message naming the problem and exit 1 (VTK's X
# window would abort the process). Usage: TestNoDisplay.sh CURVIFLOW_RENDER OUT_DIR
out=$(env -u DISPLAY "$1" --size 64 48 --steps 2 --out "$2" 2>&1)
code=$?
echo "$out"
[ "$code" -eq 1 ] || { echo "exit code $code, not 1"; exit 1; }
echo "$out" | grep -q "no display to render to: .*DISPLAY is not set" ||
  { echo "no message about the display"; exit 1; }
echo "refused with exit code 1 and a message"
