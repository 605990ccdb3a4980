# Sampling methods compared (paper Fig. 7): a fixed sphere of solute sampled with 8 000
# particles under the water column of the reduced sphere pour. This file samples it with
# the sph sampler; run it again with `--set solids.0.sampler=grid` and
# `--set solids.0.sampler=random` (scripts/figures.sh does) and compare the remaining volume
# in each run's dissolution.csv: random sampling leaves gaps and bumps at the surface and
# dissolves faster; grid and sph sampling dissolve at about the same rate.
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.005
  block_min: [0.04, 0.10, 0.04]
  block_max: [0.16, 0.25, 0.16]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.2, 0.3, 0.2]
  open_top: false
solids:
  - name: sphere
    shape: {type: sphere, radius: 0.03, translate: [0.1, 0.05, 0.1]}
    sampler: sph
    count: 8000
    density: 1200
phenomena:
  - plugin: dissolution
    specific_activation_energy: 30
writers:
  - plugin: hdf5
