# wcsph + akinci2012: 8 x 16 x 4 fluid particles at 1 cm released in a 0.3 x 0.2 x 0.04 m
# tank, 0.05 s (test_plugin_scenes).
time:
  end: 0.05
  dt_max: 1.0e-3
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.08, 0.16, 0.04]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.3, 0.2, 0.04]
