#!/usr/bin/env bash
# Regenerates the docs that come from the code: docs/scene-reference.md from the plugins'
# parameter declarations (`solvo info --markdown`). CTest fails when it is out of date.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
solvo=${1:-$root/build/cpu/apps/solvo/solvo}
"$solvo" info --markdown >"$root/docs/scene-reference.md"
echo "wrote docs/scene-reference.md"
