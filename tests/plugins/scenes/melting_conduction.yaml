# melting (heat_model conduction): the block of melting.yaml at 263.15 K on a plate at
# 373.15 K, conductivities 1000 times the real ones so that its lowest layer melts within
# 0.1 s (test_plugin_scenes).
time:
  end: 0.1
  dt_max: 1.0e-3
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.02, 0.02, 0.02]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.1, 0.1, 0.1]
  open_top: false
solids:
  - name: ice
    shape: {type: box, size: [0.04, 0.04, 0.04], translate: [0.05, 0.0205, 0.05]}
    sampler: grid
    spacing: 0.005
    density: 934
    cache: false
phenomena:
  - plugin: melting
    heat_model: conduction
    heater: {type: cylinder, radius: 0.04, height: 0.02, translate: [0.05, -0.01, 0.05]}
    heater_walls: false
    temperature: 373.15
    heater_conductivity: 50000
    conductivity: 2200
    fluid_conductivity: 600
    log: ""
