# A small bouncing block for the output tests: 7 x 9 x 7 = 441 particles, 5 outputs.
time:
  end: 0.2
  dt_max: 1.0e-3
  output_interval: 0.05
phenomena:
  - plugin: gravity_box
    block_min: [0.1, 0.5, 0.1]
    block_max: [0.4, 0.9, 0.4]
    spacing: 0.05
    initial_velocity: [1.5, 0, 0.7]
    restitution: 0.8
writers:
  - plugin: hdf5
  - plugin: vtk
