# A small bouncing block (gravity_box, 216 particles) for the sweep tests: each run takes a
# fraction of a second.
time: {end: 0.2, dt_max: 1.0e-3, output_interval: 0.1}
phenomena:
  - plugin: gravity_box
    box_min: [0, 0, 0]
    box_max: [1, 1, 1]
    block_min: [0.1, 0.5, 0.1]
    block_max: [0.4, 0.8, 0.4]
    spacing: 0.05
    initial_velocity: [1.5, 0, 0.7]
    restitution: 0.8
writers:
  - plugin: hdf5
