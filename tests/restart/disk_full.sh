#!/usr/bin/env bash
# disk_full.sh SOLVO WORKDIR: a run writing into a 1.5 MB tmpfs (mounted here, as root)
# must stop with exit 1 and a message naming the file and the error, leaving the output
# steps before it readable and no temporary file behind. Skipped (exit 77) where mounting
# is not allowed.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
solvo=$1 work=$2
mkdir -p "$work"
mnt=$(mktemp -d "$work/tmpfs-XXXXXX")
if [ "$(id -u)" != 0 ] || ! mount -t tmpfs -o size=1536k tmpfs "$mnt" 2>/dev/null; then
  echo "SKIPPED: cannot mount a tmpfs here (needs root and mount permission)"
  rmdir "$mnt"
  exit 77
fi
trap 'umount "$mnt"; rmdir "$mnt"' EXIT
out="$mnt/run"
"$solvo" run "$here/restart.yaml" --quiet --out "$out" --threads 1 --checkpoint-every 0.05 \
  2>"$work/disk_full.log"
rc=$?
cat "$work/disk_full.log"
fail=0
[ "$rc" = 1 ] || { echo "FAIL: exit code $rc, expected 1"; fail=1; }
grep -Eq "'$out/[^']+'.*(No space left on device|OutOfDiskSpace)" "$work/disk_full.log" ||
  { echo "FAIL: no message naming the file and the error"; fail=1; }
/usr/bin/python3 "$here/../output/check_partial_run.py" "$out" 1 || fail=1
left=$(find "$out" -name '*.tmp')
[ -z "$left" ] || { echo "FAIL: temporary files left: $left"; fail=1; }
exit $fail
