#!/usr/bin/env bash
# sweep.sh [SOLVO] [OUT.json]: the cost of solvo sweep itself and its pool's efficiency.
# 1. Overhead per member: 16 members of a scene that does one step of 216 particles and
#    writes nothing, one at a time (-j 1): the study's resolution (--dry-run: read and check
#    every member's scene), each child's process time beyond its member's own wall time
#    (spawn, start-up, scene load twice, result), and the table's collection.
# 2. Pool efficiency: 16 members of data/scenes/bouncing_block.yaml (39 401 particles, 2 s,
#    its hdf5 and vtk writers) on -j 2 with 1 thread each, against the members' summed wall
#    time / 2.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$here/..
solvo=${1:-$root/build/cpu/apps/solvo/solvo}
json=${2:-sweep.json}
work=$(mktemp -d)
cat >"$work/overhead.yaml" <<YAML
scene: $root/tests/apps/sweep/block.yaml
axes:
  - {key: phenomena.0.restitution, from: 0.5, to: 0.95, count: 16}
  - {key: time.max_steps, values: [1]}
  - {key: writers, values: [[]]}
measures: {surface_area: false}
YAML
cat >"$work/bouncing.yaml" <<YAML
scene: $root/data/scenes/bouncing_block.yaml
axes:
  - {key: phenomena.0.restitution, from: 0.5, to: 0.95, count: 16}
measures: {surface_area: false}
YAML
t0=$(date +%s.%N)
"$solvo" sweep "$work/overhead.yaml" --dry-run >/dev/null
t1=$(date +%s.%N)
"$solvo" sweep "$work/overhead.yaml" --out "$work/overhead" -j 1 --threads 1 2>/dev/null
t2=$(date +%s.%N)
"$solvo" sweep "$work/bouncing.yaml" --out "$work/bouncing" -j 2 --threads 1 2>/dev/null
t3=$(date +%s.%N)
python3 - "$work" "$json" "$t0" "$t1" "$t2" "$t3" <<'PY'
import json, sys
work, path = sys.argv[1], sys.argv[2]
t0, t1, t2, t3 = map(float, sys.argv[3:7])
o = json.load(open(f"{work}/overhead/results.json"))
b = json.load(open(f"{work}/bouncing/results.json"))
n = o["members"]
os_ = o["sweep"]
member = os_["summed_member_wall_s"]
res = {
    "benchmark": "sweep",
    "machine": "2 shared CPU cores",
    "date": __import__("datetime").date.today().isoformat(),
    "commit": __import__("subprocess").run(["git", "rev-parse", "--short", "HEAD"],
                                           capture_output=True, text=True).stdout.strip()
              or "unknown",
    "command": "bash bench/sweep.sh",
    "load_average_1min_at_end": __import__("os").getloadavg()[0],
    "overhead": {
        "members": n,
        "resolution_s_per_member": (t1 - t0) / n,
        "process_s_per_member": (os_["summed_process_wall_s"] - member) / n,
        "collect_s_per_member": os_["collect_s_mean"],
        "command_s_per_member_beyond_member_wall": ((t2 - t1) - member) / n,
        "member_wall_s_mean": member / n,
    },
}
bs = b["sweep"]
ideal = bs["summed_member_wall_s"] / bs["jobs"]
res["pool"] = {
    "members": b["members"], "ok": b["ok"], "jobs": bs["jobs"],
    "threads_per_member": bs["threads_per_member"],
    "pool_wall_s": bs["pool_wall_s"], "command_wall_s": t3 - t2,
    "summed_member_wall_s": bs["summed_member_wall_s"],
    "summed_over_jobs_s": ideal,
    "pool_over_ideal": bs["pool_wall_s"] / ideal,
}
ov = res["overhead"]
res["summary"] = (f"{ov['command_s_per_member_beyond_member_wall'] * 1e3:.0f} ms overhead per member; "
                  f"16 members on -j {res['pool']['jobs']}: {res['pool']['pool_over_ideal']:.3f} x "
                  f"summed member time / jobs")
print(f"overhead per member: resolution {ov['resolution_s_per_member'] * 1e3:.1f} ms, "
      f"process {ov['process_s_per_member'] * 1e3:.1f} ms, collection "
      f"{ov['collect_s_per_member'] * 1e3:.1f} ms; whole command beyond the members' wall: "
      f"{ov['command_s_per_member_beyond_member_wall'] * 1e3:.1f} ms per member")
p = res["pool"]
print(f"16 x bouncing_block on -j {p['jobs']}: pool {p['pool_wall_s']:.2f} s, members summed "
      f"{p['summed_member_wall_s']:.2f} s / {p['jobs']} = {ideal:.2f} s: ratio {p['pool_over_ideal']:.3f}")
json.dump(res, open(path, "w"), indent=2)
print("wrote", path)
PY
rm -rf "$work"
