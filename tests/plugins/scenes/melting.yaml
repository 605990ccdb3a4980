# melting (heat_model eq6): a grid-sampled block of ice on a hot pan set into the floor; its
# lowest layers melt within 0.1 s (test_plugin_scenes). The conduction variant:
# melting_conduction.yaml.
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
    heater: {type: cylinder, radius: 0.04, height: 0.02, translate: [0.05, -0.01, 0.05]}
    heater_walls: false
    temperature: 100
    temperature_gradient: [500, 0, 0]
    specific_melting_energy: 0.3
    log: ""
