#!/usr/bin/env bash
# figures.sh: the paper's dissolution scenes for their full time, and the figures of
# docs/validation.md from them.
#   bash scripts/figures.sh run SOLVO BACKEND FOLDER   each scene into FOLDER/LABEL (no
#                                                      writers: dissolution.csv and a log)
#   bash scripts/figures.sh plot FOLDER [FIGURES]      the curves into FIGURES (docs/figures)
#   bash scripts/figures.sh ensemble SOLVO BACKEND FOLDER [REPS]
#                                                      both sphere-pour pairs REPS times (5)
#   bash scripts/figures.sh counts SOLVO BACKEND FOLDER
#                                                      the sphere pour to 0.36 s at eight counts
#   bash scripts/figures.sh counts-plot FOLDER [FIGURES]
#                                                      what is left at 0.3 s against the count
#   bash scripts/figures.sh ensemble-plot FOLDER [FIGURES]
#                                                      their scatter and mean curves
#                                                      (scripts/resolution-ensemble.py)
# The runs take minutes each on a GPU (scripts/device-run.sh scenes does `run` there) and
# hours on a laptop CPU; `plot` needs /usr/bin/python3 with h5py and matplotlib.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:?run or plot}
if [ "$mode" = run ]; then
  solvo=$2 backend=$3 out=$4
  mkdir -p "$out"
  scene() {  # NAME LABEL [--set ...]: one full run, its log and dissolution.csv kept
    local name=$1 label=$2
    shift 2
    echo "== $label"
    timeout 600 "$solvo" run "$root/data/scenes/$name.yaml" --backend "$backend" --quiet \
      --set 'writers=[]' --out "$out/$label" "$@" >"$out/$label.log" 2>&1
    echo "rc $?"
    grep -E "particles \(|summary|error" "$out/$label.log"
  }
  scene sphere_pour sphere_pour
  scene sphere_pour_fine sphere_pour_fine
  scene sphere_pour_small_coarse sphere_pour_small_coarse
  scene sphere_pour_small_fine sphere_pour_small_fine
  for s in sph grid random; do scene sphere_samplers "sphere_samplers_$s" --set "solids.0.sampler=$s"; done
  scene spinning_bunny spinning_bunny
  scene spinning_bunny_no_spin spinning_bunny_no_spin
  scene bunny_resolutions bunny_resolutions
  scene bunny_density_ratios bunny_density_ratios
  scene antacid_pills antacid_pills
  exit 0
fi
if [ "$mode" = ensemble ]; then
  # GPU runs differ from run to run (atomics order the sums): the resolution difference
  # is measured over repeated runs.
  solvo=$2 backend=$3 out=$4 reps=${5:-5}
  mkdir -p "$out"
  for rep in $(seq 1 "$reps"); do
    for name in sphere_pour sphere_pour_fine sphere_pour_small_coarse sphere_pour_small_fine; do
      timeout 600 "$solvo" run "$root/data/scenes/$name.yaml" --backend "$backend" --quiet \
        --set 'writers=[]' --out "$out/$name-$rep" >"$out/$name-$rep.log" 2>&1
      echo "$name $rep rc $? $(grep -E 'steps to t' "$out/$name-$rep.log" | sed 's/.*summary: //')"
    done
  done
  exit 0
fi
if [ "$mode" = counts ]; then
  # The sphere pour's sphere at eight particle counts, to just after the first impact.
  solvo=$2 backend=$3 out=$4
  mkdir -p "$out"
  for n in 5000 6500 8538 11000 14000 18000 22274 28000; do
    timeout 300 "$solvo" run "$root/data/scenes/sphere_pour.yaml" --backend "$backend" --quiet \
      --set 'writers=[]' --set time.end=0.36 --set solids.0.count=$n --out "$out/n$n" \
      >"$out/n$n.log" 2>&1
    echo "n$n rc $?"
  done
  exit 0
fi
in=${2:?FOLDER} figures=${3:-$root/docs/figures}
if [ "$mode" = counts-plot ]; then
  /usr/bin/python3 "$root/scripts/pour-counts.py" "$figures/sphere_pour_counts.png" 0.3 \
    $(ls -d "$in"/n[0-9]*/ | sed 's|/$||')
  exit 0
fi
if [ "$mode" = ensemble-plot ]; then
  runs() { ls -d "$in/$1"-[0-9]* | grep -v '\.log$' | paste -sd,; }
  for pair in "sphere_pour sphere_pour_fine" "sphere_pour_small_coarse sphere_pour_small_fine"; do
    set -- $pair
    /usr/bin/python3 "$root/scripts/resolution-ensemble.py" "$figures/${1%_coarse}_ensemble.png" \
      "$(runs "$1")" "$(runs "$2")"
  done
  exit 0
fi
curves() { /usr/bin/python3 "$root/scripts/dissolution-curves.py" "$figures/$1.png" "${@:2}"; }
curves sphere_pour "8538 particles=$in/sphere_pour" "22274 particles=$in/sphere_pour_fine"
curves sphere_pour_small_gpu "2000 particles=$in/sphere_pour_small_coarse" \
  "5000 particles=$in/sphere_pour_small_fine"
curves sphere_samplers "sph=$in/sphere_samplers_sph" "grid=$in/sphere_samplers_grid" \
  "random=$in/sphere_samplers_random"
curves bunny_resolutions "6 mm=$in/bunny_resolutions:coarse" "4 mm=$in/bunny_resolutions:fine" \
  "6 mm + 4 mm=$in/bunny_resolutions:mixed" \
  "6 mm + 4 mm, E0 per particle=$in/bunny_resolutions:mixed_per_particle"
curves bunny_density_ratios "ratio 0.5=$in/bunny_density_ratios:ratio_0_5" \
  "ratio 1=$in/bunny_density_ratios:ratio_1" "ratio 2=$in/bunny_density_ratios:ratio_2"
[ -s "$in/antacid_pills/dissolution.csv" ] &&
  curves antacid_pills "pill a=$in/antacid_pills:pill_a" "pill b=$in/antacid_pills:pill_b"
exit 0
