# A fixed cube of 8 cm held fully under 9 cm of still water: the fluid's force on it against
# Archimedes' rho0 g V (5.023 N), without a water level to measure. Session 14's analysis of
# the floating cube's deficit (bench/results/session14_cpu/README.md).
time:
  end: 1.5
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.3, 0.25, 0.3]
  alpha: 0.05
  hydrostatic_start: true
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.3, 0.3, 0.3]
solids:
  - name: cube
    shape: {type: box, size: [0.08, 0.08, 0.08], translate: [0.15, 0.12, 0.15]}
    sampler: {plugin: grid, offset: [0.5, 0.5, 0.5]}
    spacing: 0.005
    density: 500
    motion: fixed
rigid:
  plugin: rigid_bodies
writers:
  - plugin: hdf5
    fields: "position, phase, boundary_force, pressure, density, mass"
