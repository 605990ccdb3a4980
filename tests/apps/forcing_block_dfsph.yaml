# forcing_block.yaml with dfsph (docs/dfsph.md). A block of water far from the walls, no gravity: only the forcing adds momentum (the SPH
# pair forces conserve it), so the fluid's mean velocity follows the forcing exactly.
# tests/apps/check_forcing.py runs it three ways (--set on phenomena.0).
time: {end: 0.1, dt_max: 1.0e-3, output_interval: 0.05}
fluid:
  plugin: dfsph
  spacing: 0.01
  block_min: [0.1, 0.1, 0.1]
  block_max: [0.2, 0.2, 0.2]
  gravity: [0, 0, 0]
  speed_of_sound: 10   # m/s: the reference speed of the artificial viscosity (as wcsph's)
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.3, 0.3, 0.3]
phenomena:
  - plugin: forcing
    acceleration: [1, 0, 0]
writers:
  - {plugin: hdf5, fields: "phase, velocity"}
