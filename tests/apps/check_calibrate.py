"""solvo calibrate against tables made from known coefficients of Eq. 5.

usage: check_calibrate.py SOLVO FOLDER
1. Exact data, T = exp(alpha E0) / (theta S^beta) with alpha = 40 1/J, theta = 2e-3,
   beta = 1.3, at 5 energies x 3 areas (the paper's 4.83 : 6.0 : 8.20): the fit returns them
   to 1e-6 relative (least squares on exact data: rounding only), R^2 = 1.
2. The same with 5 % log-normal noise (seeded): each coefficient's 95 % interval holds the
   true value (a fixed seed, so the test is deterministic; the intervals are t-based, so for
   this seed the check is reproducible, and a wrong standard error would miss).
3. --fit ... --time T --area S gives the E0 that the coefficients give, and --e0 back the T.
4. Bad tables: too few rows, a missing column, a non-positive time: exit 2, message naming
   the file (and the line).
"""
import json
import math
import os
import random
import subprocess
import sys

solvo, folder = sys.argv[1:3]
os.makedirs(folder, exist_ok=True)
alpha, theta, beta = 40.0, 2e-3, 1.3
areas = [4.83e-3, 6.0e-3, 8.20e-3]
energies = [0.02, 0.04, 0.06, 0.08, 0.10]
failures = 0


def expect(ok, what):
    global failures
    failures += not ok
    print(("ok: " if ok else "FAILED: ") + what)


def table(path, noise=0.0, rows=None):
    rng = random.Random(7)
    with open(path, "w") as f:
        f.write("member,activation_energy,surface_area,dissolution_time,status\n")
        for i, (e0, s) in enumerate(rows or [(e, s) for e in energies for s in areas]):
            t = math.exp(alpha * e0) / (theta * s ** beta) * math.exp(rng.gauss(0, noise))
            f.write(f"m{i},{e0!r},{s!r},{t!r},ok\n")


def run(*args, code=0):
    p = subprocess.run([solvo, "calibrate", *args], capture_output=True, text=True)
    expect(p.returncode == code, f"calibrate {' '.join(args)} exits {p.returncode} (want {code})")
    return p.stdout + p.stderr


exact = f"{folder}/exact.csv"
table(exact)
run(exact, "--out", f"{folder}/exact.json")
fit = json.load(open(f"{folder}/exact.json"))["beta_free"]
for name, want in [("alpha", alpha), ("theta", theta), ("beta", beta)]:
    expect(abs(fit[name] / want - 1) < 1e-6, f"exact {name} = {fit[name]!r} (true {want})")
expect(abs(fit["r2"] - 1) < 1e-9, f"exact R^2 = {fit['r2']!r}")

noisy = f"{folder}/noisy.csv"
table(noisy, noise=0.05)
run(noisy, "--out", f"{folder}/noisy.json")
fit = json.load(open(f"{folder}/noisy.json"))["beta_free"]
expect(abs(fit["alpha"] - alpha) <= fit["alpha_ci95"],
       f"alpha {fit['alpha']:.4g} +- {fit['alpha_ci95']:.3g} holds {alpha}")
expect(abs(math.log(fit["theta"] / theta)) <= fit["ln_theta_ci95"],
       f"ln theta {math.log(fit['theta']):.4g} +- {fit['ln_theta_ci95']:.3g} holds {math.log(theta):.4g}")
expect(abs(fit["beta"] - beta) <= fit["beta_ci95"],
       f"beta {fit['beta']:.4g} +- {fit['beta_ci95']:.3g} holds {beta}")
expect(len(fit["residuals_ln_T"]) == 15, "a residual per row")

s = 7.0e-3  # an area and (below) a time inside the table's range, not in it
t_want = math.exp(alpha * 0.05) / (theta * s ** beta)
e0 = float(run("--fit", f"{folder}/exact.json", "--time", str(t_want), "--area", str(s)).split()[0])
e0_true = (math.log(t_want) + math.log(theta) + beta * math.log(s)) / alpha
expect(abs(e0 / e0_true - 1) < 1e-5, f"E0 for {t_want} s: {e0:.6g} (true {e0_true:.6g})")
t = float(run("--fit", f"{folder}/exact.json", "--e0", str(e0), "--area", str(s)).split()[0])
expect(abs(t / t_want - 1) < 1e-5, f"T for that E0: {t:.6g} (want {t_want})")

few = f"{folder}/few.csv"
table(few, rows=[(0.02, 4.83e-3), (0.04, 6.0e-3), (0.06, 8.2e-3)])
expect("3 rows for 3 coefficients" in run(few, code=2), "too few rows: named")
with open(f"{folder}/nocol.csv", "w") as f:
    f.write("activation_energy,dissolution_time\n0.1,3\n")
expect("nocol.csv:1: the table has no column 'surface_area'" in run(f"{folder}/nocol.csv", code=2),
       "a missing column: file and line named")
with open(f"{folder}/neg.csv", "w") as f:
    f.write("activation_energy,surface_area,dissolution_time\n0.1,0.005,3\n0.2,0.005,-1\n")
expect("neg.csv:3 (dissolution_time): the dissolution time must be positive"
       in run(f"{folder}/neg.csv", code=2), "a negative time: file, line and column named")
sys.exit(1 if failures else 0)
