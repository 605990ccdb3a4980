#!/usr/bin/env bash
# stop_run.sh SOLVO OUT_DIR SIGNAL EXPECTED_EXIT: starts a long run, sends SIGNAL after
# 1.5 s, checks the exit code and that every step written so far is readable.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=$1 out=$2 signal=$3 expected=$4
rm -rf "$out"
"$solvo" run "$here/small_scene.yaml" --out "$out" --quiet \
  --set time.end=1000 --set time.output_interval=0.005 &
pid=$!
sleep 1.5
kill "-$signal" "$pid"
wait "$pid"
rc=$?
if [ "$rc" != "$expected" ]; then
  echo "exit code $rc after SIG$signal, expected $expected"
  exit 1
fi
/usr/bin/python3 "$here/check_partial_run.py" "$out" 2
