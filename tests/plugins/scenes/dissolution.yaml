# dissolution + the sph sampler: water at 1 cm dropped on a ball of 400 sph-sampled
# particles with a low activation energy, so that its top dissolves within 0.1 s
# (test_plugin_scenes).
time:
  end: 0.1
  dt_max: 1.0e-3
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0.01, 0.07, 0.01]
  block_max: [0.09, 0.12, 0.09]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.1, 0.15, 0.1]
solids:
  - name: ball
    shape: {type: sphere, radius: 0.025, translate: [0.05, 0.03, 0.05]}
    sampler: {plugin: sph, iterations: 40}
    count: 400
    density: 1200
    cache: false
phenomena:
  - plugin: dissolution
    specific_activation_energy: 0.5
    log: ""
