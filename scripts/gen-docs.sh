#!/usr/bin/env bash
# Regenerates the docs that come from the code: docs/scene-reference.md from the plugins'
# parameter declarations (`solvo info --markdown`) and docs/study-reference.md from the study
# file's (`solvo info --study-markdown`). CTest fails when either is out of date.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
solvo=${1:-$root/build/cpu/apps/solvo/solvo}
"$solvo" info --markdown >"$root/docs/scene-reference.md"
"$solvo" info --study-markdown >"$root/docs/study-reference.md"
echo "wrote docs/scene-reference.md and docs/study-reference.md"
