#!/usr/bin/env bash
# check_scene_error.sh SOLVO SCENE REGEX [EXTRA ARGS...]: `solvo run` must exit 2, print an
# error matching REGEX, and write nothing to the output folder.
set -uo pipefail
solvo=$1 scene=$2 regex=$3
shift 3
out=$(mktemp -d)/out
msg=$("$solvo" run "$scene" --out "$out" --quiet "$@" 2>&1)
rc=$?
printf '%s\n' "$msg"
[ "$rc" = 2 ] || { echo "FAIL: exit code $rc, expected 2"; exit 1; }
grep -Eq -- "$regex" <<<"$msg" || { echo "FAIL: no line matches /$regex/"; exit 1; }
[ ! -e "$out" ] || { echo "FAIL: $out was created"; exit 1; }
echo "OK"
