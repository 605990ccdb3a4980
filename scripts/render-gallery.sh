#!/usr/bin/env bash
# Runs the scenes of docs/gallery.md and renders each with its view script
# (paraview/views/) into docs/figures/gallery/NAME.png. About 5 minutes on 2 idle CPU cores
# (the scenes' run times in docs/validation.md).
#
#   bash scripts/render-gallery.sh                 # every scene below
#   bash scripts/render-gallery.sh dam_break ...   # some of them
#   RENDER_ONLY=1 bash scripts/render-gallery.sh   # re-render the runs already in out/gallery
#
# Each scene: SOLVO run SCENE.yaml --out out/gallery/NAME [ARGS], then
# scripts/pvpython paraview/views/VIEW.py out/gallery/NAME --out docs/figures/gallery/NAME.png
# [ARGS] (under xvfb-run where there is no display); the commands are printed as they run.
# SOLVO defaults to build/cpu/apps/solvo/solvo.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
solvo=${SOLVO:-build/cpu/apps/solvo/solvo}
runs=out/gallery
figures=docs/figures/gallery

# name | scene file | view script | extra arguments of solvo run | of the view script.
# The sphere pour stops at 0.4 s, after the splash and the first dissolution: the full
# second takes 2.5 minutes on 2 idle cores and many times that on a loaded machine.
gallery=(
  "bouncing_block|data/scenes/bouncing_block.yaml|bouncing_block||"
  "dam_break|data/scenes/dam_break.yaml|dam_break||"
  "sphere_pour_small_coarse|data/scenes/sphere_pour_small_coarse.yaml|sphere_pour|--set time.end=0.4|--times 0 0.1 0.2 0.4"
  "river_bed_ci|data/scenes/river_bed_ci.yaml|river_bed||--times 0 0.5 1.0 1.5"
  "river_bed_sediment_ci|data/scenes/river_bed_sediment_ci.yaml|river_bed||--times 0 0.5 1.0 1.5"
)

wanted=("$@")
xvfb=()
if [ -z "${DISPLAY:-}" ]; then
  # -noreset: see tests/output/run_and_render.sh
  xvfb=(xvfb-run -a -n $((100 + RANDOM % 800)) -s "-noreset -screen 0 1280x1024x24")
fi
mkdir -p "$runs" "$figures"
for entry in "${gallery[@]}"; do
  IFS='|' read -r name scene view run_args view_args <<<"$entry"
  if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " == *" $name "* ]]; then continue; fi
  if [ -z "${RENDER_ONLY:-}" ]; then
    echo "+ $solvo run $scene --out $runs/$name $run_args"
    # shellcheck disable=SC2086  # the extra arguments are words
    "$solvo" run "$scene" --out "$runs/$name" $run_args
  fi
  echo "+ scripts/pvpython paraview/views/$view.py $runs/$name --out $figures/$name.png $view_args"
  # shellcheck disable=SC2086
  "${xvfb[@]}" scripts/pvpython "paraview/views/$view.py" "$runs/$name" \
    --out "$figures/$name.png" $view_args
done
