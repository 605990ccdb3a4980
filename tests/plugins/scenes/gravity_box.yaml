# gravity_box: a 7 x 9 x 7 block thrown sideways for 0.2 s, short of every wall
# (test_plugin_scenes).
time:
  end: 0.2
  dt_max: 1.0e-3
phenomena:
  - plugin: gravity_box
    block_min: [0.1, 0.5, 0.1]
    block_max: [0.4, 0.9, 0.4]
    spacing: 0.05
    initial_velocity: [1.5, 0, 0.7]
