#!/usr/bin/env bash
# scene_opens.sh SOLVO SCENE OUT [full|until=T]: runs the first steps of a shipped scene (with
# `full`: all of it, to its end time; with `until=T`: to t = T s) as a user would (`solvo run`, its own writers), then
# opens what it wrote in ParaView (pvpython): every .xdmf and .pvd must load with the
# particle count of the run's log, and a scene with solids must have solid particles in its
# phase array; a dissolution scene must have written dissolution.csv.
set -euo pipefail
solvo=$1 scene=$2 out=$3 length=${4:-first}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
rm -rf "$out"
mkdir -p "$(dirname "$out")"
steps=(--set time.max_steps=3)
[ "$length" = full ] && steps=()
[[ "$length" == until=* ]] && steps=(--set "time.end=${length#until=}")
"$solvo" run "$scene" --quiet --out "$out" "${steps[@]}" 2>&1 | tee "$out.log"
particles=$(sed -n 's/.* \([0-9]*\) particles (.*/\1/p' "$out.log" | head -1)
if grep -q "plugin: dissolution" "$scene"; then
  test "$(wc -l <"$out/dissolution.csv")" -ge 3  # header, t = 0, the last step
fi
solids=0
grep -q "^solids:" "$scene" && solids=1
"$root/scripts/pvpython" "$here/open_scene_output.py" "$out" "$particles" "$solids"
