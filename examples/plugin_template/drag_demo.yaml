# The template plugin at work: a thrown block slowed by drag while it falls.
# solvo run drag_demo.yaml --plugin build/libdrag.so
time:
  end: 0.5
  dt_max: 1.0e-3
  output_interval: 0.1
phenomena:
  - plugin: gravity_box
    block_min: [0.1, 0.5, 0.1]
    block_max: [0.3, 0.7, 0.3]
    spacing: 0.05
    initial_velocity: [2, 0, 0]
  - plugin: drag
    relaxation_time: 0.2
writers:
  - plugin: hdf5
