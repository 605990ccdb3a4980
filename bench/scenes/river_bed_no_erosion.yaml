# Benchmark scene of bench/erosion_cost.sh: data/scenes/river_bed.yaml without erosion (no
# dissolution plugin, no strata), the same water, terrain and forcing; written from it by
# yaml.safe_dump (regenerate it when river_bed.yaml changes).
time: {end: 3.0, dt_max: 0.001, output_interval: 0.05}
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.8, 0.2, 0.32]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.8, 0.4, 0.32]
  periodic: x
  open_top: false
  solid_volume: particle
solids:
- name: terrain
  shape:
    type: heightfield
    size: [0.8, 0.32]
    height_scale: 0.08
    base: -0.03
    seed: 7
    octaves: 5
    frequency: 3
    tile: x
    translate: [0.4, 0.03, 0.16]
  sampler: grid
  spacing: 0.00794
  density: 2000
phenomena:
- plugin: forcing
  target_velocity: [0.5, 0, 0]
  relaxation_time: 0.2
writers: []
