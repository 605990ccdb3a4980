# restart.yaml with dfsph (docs/dfsph.md). The restart tests (tests/restart): a tiny dam break (800 fluid particles at 1 cm) that
# runs into a dynamic 4 cm block on the floor; the block dissolves, splits and moves as
# rigid bodies, so a checkpoint must hold every kind of state solvo keeps: columns, rigid
# bodies, the dissolution log, the writers' series. Output every 0.02 s, both writers.
time:
  end: 0.2
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: dfsph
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
    shape: {type: box, size: [0.04, 0.04, 0.04], translate: [0.22, 0.02, 0.02]}
    sampler: grid
    spacing: 0.01
    density: 1200
    motion: dynamic
rigid:
  plugin: rigid_bodies
phenomena:
  - plugin: dissolution
    specific_activation_energy: 0.2
writers:
  - plugin: hdf5
  - plugin: vtk
