# sediment with the flow off: water at rest (hydrostatic start) in a closed 8 x 12 x 8 cm tank
# at 1 cm, a pebble of 2650 kg/m^3 above it (fixed, in the air under the lid) that never
# dissolves (its E0 is out of reach), as the grains' solid; test_sediment seeds grains in the
# water and measures their settling velocity against Stokes' law. The residual motion of the water is a few mm/s.
time:
  end: 1.0
  dt_max: 1.0e-3
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.08, 0.09, 0.08]
  hydrostatic_start: true
  kernel: cubic_spline
  wall_pressure: hydrostatic
  alpha: 0.3               # strong damping: the coarse tank would slosh at 5 to 10 cm/s
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.08, 0.12, 0.08]
  open_top: false
solids:
  - name: pebble
    shape: {type: box, size: [0.02, 0.02, 0.02], translate: [0.06, 0.11, 0.06]}
    sampler: grid
    spacing: 0.01
    density: 2650
    cache: false
phenomena:
  - plugin: dissolution
    activation_energy: 1.0e+9
    log: ""
  - plugin: sediment
    log: ""
