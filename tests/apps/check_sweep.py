"""solvo sweep on the local pool, as a user runs it.

usage: check_sweep.py SOLVO STUDIES_FOLDER WORK_FOLDER
1. four.yaml (two restitutions x two end times linked with their output intervals): four
   members in the named folders, each with its resolved scene, log, output and result; the
   table has the parameters as given and the steps each end time takes (end / dt_max).
2. A second sweep into the same folder is refused and changes nothing; --resume reruns only
   the member whose result was removed.
3. failing.yaml: the member whose fluid lies outside its container is recorded as failed with
   its log and error, the others complete, the exit code is 4.
4. Ctrl-C (SIGINT) during a long sweep: exit 130, no member process left, the members that
   ran are "interrupted", the rest "pending"; --resume with a changed study is refused.
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

solvo, studies, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = 0


def expect(ok, what):
    global failures
    failures += not ok
    print(("ok: " if ok else "FAILED: ") + what)


def sweep(*args):
    p = subprocess.run([solvo, "sweep", *args], capture_output=True, text=True)
    print(p.stderr[-2000:])
    return p


def rows(folder):
    with open(os.path.join(folder, "results.csv")) as f:
        return list(csv.DictReader(f))


# 1. Four members.
out = os.path.join(work, "four")
p = sweep(os.path.join(studies, "four.yaml"), "--out", out)
expect(p.returncode == 0, f"four.yaml exits 0 (got {p.returncode})")
r = rows(out)
want = {("0.5", "0.1", "0.05"), ("0.5", "0.2", "0.1"), ("0.9", "0.1", "0.05"), ("0.9", "0.2", "0.1")}
got = {(x["restitution"], x["end"], x["output_interval"]) for x in r}
expect(got == want, f"members are the product of restitution and the linked pair: {sorted(got)}")
expect(all(x["status"] == "ok" for x in r), "every member ok")
expect(all(int(x["steps"]) == round(float(x["end"]) / 1e-3) for x in r), "steps = end / dt_max")
for x in r:
    m = os.path.join(out, "members", x["folder"])
    expect(all(os.path.exists(os.path.join(m, f)) for f in
               ("scene.yaml", "log.txt", "member.json", "result.json", "output/particles.h5")),
           f"member {x['folder']} has its scene, log, result and output")
expect(r[0]["folder"] == "e0.5_t0.1", f"member_folder names the folders ({r[0]['folder']})")
j = json.load(open(os.path.join(out, "results.json")))
expect(j["ok"] == 4 and len(j["results"]) == 4 and j["solvo_version"], "results.json: 4 ok")

# 2. No overwrite; --resume.
before = open(os.path.join(out, "results.csv")).read()
p = sweep(os.path.join(studies, "four.yaml"), "--out", out)
expect(p.returncode == 2 and "--resume continues it" in p.stderr, "a second sweep is refused")
expect(open(os.path.join(out, "results.csv")).read() == before, "and changes nothing")
os.remove(os.path.join(out, "members", "e0.9_t0.1", "result.json"))
mtime = os.path.getmtime(os.path.join(out, "members", "e0.5_t0.1", "result.json"))
p = sweep(os.path.join(studies, "four.yaml"), "--out", out, "--resume")
expect(p.returncode == 0 and "3 member(s) complete, 1 to run" in p.stderr, "--resume runs one")
expect(os.path.getmtime(os.path.join(out, "members", "e0.5_t0.1", "result.json")) == mtime,
       "a complete member is not rerun")
expect(sum(x["status"] == "ok" for x in rows(out)) == 4, "the table is complete again")

# 3. A failing member.
out = os.path.join(work, "failing")
p = sweep(os.path.join(studies, "failing.yaml"), "--out", out)
expect(p.returncode == 4, f"a sweep with a failed member exits 4 (got {p.returncode})")
r = rows(out)
expect([x["status"] for x in r] == ["ok", "failed", "ok"], f"statuses {[x['status'] for x in r]}")
expect("outside the container" in r[1]["error"], f"the error is recorded: {r[1]['error'][:80]}")
expect("outside the container" in open(os.path.join(out, "members", "1", "log.txt")).read(),
       "and the log kept")

# 4. Ctrl-C.
out = os.path.join(work, "long")
study = os.path.join(work, "long.yaml")
with open(study, "w") as f:
    f.write(f"scene: {os.path.join(studies, 'block.yaml')}\n"
            "axes:\n  - {key: time.end, values: [5000, 5000, 5000]}\n"
            "  - {key: writers, values: [[]]}\n")
proc = subprocess.Popen([solvo, "sweep", study, "--out", out, "-j", "2", "--threads", "1"],
                        stderr=subprocess.PIPE, text=True)
time.sleep(2)
proc.send_signal(signal.SIGINT)
try:
    err = proc.communicate(timeout=60)[1]
except subprocess.TimeoutExpired:
    proc.kill()
    err = ""
expect(proc.returncode == 130, f"Ctrl-C: exit 130 (got {proc.returncode})")
left = subprocess.run(["pgrep", "-f", f"sweep member {out}"], capture_output=True, text=True)
expect(left.stdout.strip() == "", "no member process left")
st = [x["status"] for x in rows(out)]
expect(st == ["interrupted", "interrupted", "pending"], f"statuses after Ctrl-C: {st}")
with open(study, "w") as f:
    f.write(f"scene: {os.path.join(studies, 'block.yaml')}\n"
            "axes:\n  - {key: time.end, values: [5000, 5000, 5000]}\n"
            "  - {key: writers, values: [[]]}\n  - {key: time.max_steps, values: [50]}\n")
p = sweep(study, "--out", out, "--resume")
expect(p.returncode == 2 and "members differ" in p.stderr, "--resume of a changed study is refused")
sys.exit(1 if failures else 0)
