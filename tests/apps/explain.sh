#!/usr/bin/env bash
# explain.sh SOLVO SCENE...: `solvo run --explain` on each scene exits 0 without writing
# output, prints every stage of the pipeline and names every plugin the scene lists.
set -euo pipefail
solvo=$1
shift
for scene in "$@"; do
  out=$("$solvo" run "$scene" --explain --quiet 2>/dev/null)
  for stage in neighbours density forces integrate phenomena output; do
    grep -q "^  $stage:$" <<<"$out" || { echo "$scene: no stage '$stage' in:"; echo "$out"; exit 1; }
  done
  # Samplers are the solids' (listed as `solids`), not plugins of the pipeline.
  for plugin in $(sed -n 's/.*plugin: *\([a-z0-9_]*\).*/\1/p' "$scene" | grep -vxE 'grid|random|poisson|sph'); do
    grep -q "^  $plugin (" <<<"$out" || { echo "$scene: plugin '$plugin' not listed in:"; echo "$out"; exit 1; }
  done
  echo "$scene: $(grep -c '^    ' <<<"$out") lines of pipeline"
done
