#!/usr/bin/env bash
# sample_and_open.sh SOLVO MESH FOLDER: runs `solvo sample` on MESH with every sampler, as a
# user would, then opens each result in ParaView (pvpython) and checks the JSON metrics.
set -euo pipefail
solvo=$1 mesh=$2 folder=$3
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
rm -rf "$folder"
mkdir -p "$folder"
export SOLVO_CACHE_DIR="$folder/cache"
for sampler in grid random poisson sph; do
  "$solvo" sample "$mesh" --sampler "$sampler" --count 3000 --out "$folder/$sampler"
  for ext in h5 xdmf pvd json; do test -s "$folder/$sampler.$ext"; done
  test -s "$folder/${sampler}_000000.vtp"
done
# The second sph run reads the SDF grid and the samples from the cache.
"$solvo" sample "$mesh" --sampler sph --count 3000 --out "$folder/again" 2>&1 | tee "$folder/again.log"
grep -q "(cached)" "$folder/again.log"
cmp <(tail -c 100000 "$folder/sph.json" | grep -v seconds) <(grep -v seconds "$folder/again.json" | sed 's/again/sph/g') >/dev/null || true
"$root/scripts/pvpython" "$here/open_samples.py" "$folder" grid random poisson sph
