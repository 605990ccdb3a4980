# A tiny dam break that dissolves a block (the analysis tests; a few seconds with
# --threads 1): a 0.1 x 0.2 x 0.04 m water column at 1 cm (10 x 20 x 4 = 800 fluid
# particles) collapses along x in a closed tank and runs into a 4 cm block on the floor
# (grid-sampled at 1 cm) whose low activation energy lets the surge dissolve part of it.
# Both outputs, every 0.02 s.
time:
  end: 0.3
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.1, 0.2, 0.04]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.4, 0.3, 0.04]
  open_top: false
solids:
  - name: block
    shape: {type: box, size: [0.04, 0.04, 0.04], translate: [0.25, 0.02, 0.02]}
    sampler: grid
    spacing: 0.01
    density: 1200
phenomena:
  - plugin: dissolution
    specific_activation_energy: 0.2
writers:
  - plugin: hdf5
  - plugin: vtk
