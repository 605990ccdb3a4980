# rigid_bodies: two 5 cm cubes sampled at 1 cm (one light, one heavy) dropped
# into shallow water from 5 mm above it, 0.06 s (test_plugin_scenes).
time:
  end: 0.06
  dt_max: 1.0e-3
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.2, 0.04, 0.1]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.2, 0.2, 0.1]
solids:
  - name: light
    shape: {type: box, size: [0.05, 0.05, 0.05], translate: [0.05, 0.07, 0.05]}
    sampler: grid
    spacing: 0.01
    density: 500
    motion: dynamic
  - name: heavy
    shape: {type: box, size: [0.05, 0.05, 0.05], translate: [0.14, 0.07, 0.05]}
    sampler: grid
    spacing: 0.01
    density: 2000
    motion: dynamic
rigid:
  plugin: rigid_bodies
