# akinci2013: the dam break of dam_break.yaml with surface tension and adhesion, in the
# fluid's force pass (test_plugin_scenes).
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
phenomena:
  - plugin: akinci2013
    surface_tension: 2
    adhesion: 1
