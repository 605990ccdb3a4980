#!/usr/bin/env bash
# run_and_render.sh SOLVO OUT_DIR: runs the small scene, then renders it headless with the
# views of paraview/views/ from the .xdmf and the .pvd and checks the pictures (render_views.py).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
solvo=$1 out=$2
rm -rf "$out"
"$solvo" run "$here/small_scene.yaml" --out "$out" --quiet
xvfb=()
if [ -z "${DISPLAY:-}" ]; then
  # -noreset: pvpython connects once early and disconnects; an X server that resets then
  # refuses the next connection now and again ("bad X server connection"). -a looks for a
  # free display from -n on: a random start keeps runs started together apart.
  xvfb=(xvfb-run -a -n $((100 + RANDOM % 800)) -s "-noreset -screen 0 1280x1024x24")
fi
"${xvfb[@]}" "$root/scripts/pvpython" "$here/render_views.py" "$out"
