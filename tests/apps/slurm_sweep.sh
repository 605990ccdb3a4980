#!/usr/bin/env bash
# slurm_sweep.sh SOLVO STUDY WORKDIR: `solvo sweep --launcher slurm` on a real single-node
# Slurm cluster started here (Debian's munge and slurm-wlm): munged with a fresh key,
# slurmctld and slurmd with a slurm.conf in WORKDIR, running as the current user. Submits the
# study as a job array, collects the table while tasks run and after they end, resubmits one
# member with --resume, runs the same study on the local pool and compares the two tables
# (every column but the timings). The
# daemons it started are stopped on exit. Exit 77 (CTest: skipped) with the reason when a
# daemon cannot start.
set -u
solvo=$1 study=$2 work=$3
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }
for p in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$p" >/dev/null || skip "$p is not in PATH (Debian: munge, slurm-wlm; the daemons are in /usr/sbin)"
done
rm -rf "$work" && mkdir -p "$work"/{munge,state,spool,log} || fail "cannot create $work"
chmod 700 "$work/munge"
pids=()
cleanup() {
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
}
trap cleanup EXIT
trap "exit 1" INT TERM

# munge: a key of its own and a socket in the work folder.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/log/munged.log" >"$work/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || skip "munged did not start: $(tail -3 "$work/log/munged.log" 2>/dev/null)"

host=$(hostname -s)
port=$((20000 + $$ % 20000))
export SLURM_CONF="$work/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=solvotest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=solvo Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
state=
for _ in $(seq 100); do
  state=$(sinfo -h -o %t 2>/dev/null | head -1)
  [ "$state" = idle ] && break
  sleep 0.3
done
if [ "$state" != idle ]; then
  for d in slurmctld slurmd; do tail -5 "$work/log/$d.log" "$work/log/$d.out" 2>/dev/null; done
  skip "the Slurm node did not come up (state '$state'); daemon logs above"
fi
echo "cluster up: $(sinfo -h -o '%P %D %t %c cpus')"

"$solvo" sweep "$study" --launcher slurm --partition solvo --time-limit 00:10:00 --out "$work/slurm" || fail "submission failed"
job=$(cat "$work/slurm/slurm_job") || fail "no job id written"
echo "job $job submitted"
"$solvo" sweep collect "$work/slurm" || fail "collect while the job runs failed"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && echo "job $job finished" || fail "job $job still queued after 5 minutes"
"$solvo" sweep collect "$work/slurm" || { cat "$work"/slurm/slurm-*.out; fail "collect after the job failed"; }
# --resume on Slurm: only the member whose result is gone is submitted again.
rm "$work/slurm/members/$(ls "$work/slurm/members" | head -1)/result.json"
"$solvo" sweep "$study" --launcher slurm --partition solvo --resume --out "$work/slurm" || fail "resubmission failed"
grep -q "^#SBATCH --array=0-0$" "$work/slurm/sweep.sbatch" || fail "--resume submitted more than the one member"
job=$(cat "$work/slurm/slurm_job")
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.5
done
"$solvo" sweep collect "$work/slurm" || fail "collect after --resume failed"
"$solvo" sweep "$study" --out "$work/local" -j 2 || fail "the local pool failed"
/usr/bin/python3 - "$work/slurm/results.csv" "$work/local/results.csv" <<'PY' || fail "tables differ"
import csv, sys
timing = {"wall_s", "steps_per_s", "solvo_version"}
a, b = (list(csv.DictReader(open(p))) for p in sys.argv[1:3])
print(f"{len(a)} rows from Slurm, {len(b)} from the local pool")
assert len(a) == len(b) == 4, "four members each"
for ra, rb in zip(a, b):
    assert ra["status"] == "ok", ra
    for k in ra:
        if k not in timing:
            assert ra[k] == rb[k], (k, ra[k], rb[k])
print("equal but for the timings")
PY
echo "passed"
