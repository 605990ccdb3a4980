# Output-cost benchmark: 97 336 particles, 1000 steps, an output every 100 steps.
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.1
phenomena:
  - plugin: gravity_box
    block_min: [0.05, 0.05, 0.05]
    block_max: [0.95, 0.95, 0.95]
    spacing: 0.02
    initial_velocity: [0.3, 0, 0.2]
writers:
  - plugin: hdf5
  - plugin: vtk
