# Bunny melting on a hot pan (paper section 8.3, Fig. 17, left). An ice bunny
# (934 kg/m^3) rests on a circular pan set into the container's floor and melts into water
# (1000 kg/m^3) from below by Eq. 6 (plugin melting, docs/melting.md); as its lowest layers
# melt it sinks onto the pan. The melt log is melting.csv in the output folder.
# Reduced for regular checks (bunny_melting_hot.yaml is the full scene): a coarse
# bunny, a small box, to a little past half melted.
time:
  end: 0.9
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.01
  # A little water in one corner (the fluid plugin starts with a block); the melt joins it.
  block_min: [0, 0, 0]
  block_max: [0.03, 0.02, 0.03]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.18, 0.16, 0.18]
  open_top: false
  # The solid's own volumes V / N for its particles' Psi (docs/validation.md, "Archimedes").
  solid_volume: particle
solids:
  - name: bunny
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.09, 0.0645, 0.09]}
    sampler: sph
    spacing: 0.008
    density: 934
    motion: dynamic
rigid:
  plugin: rigid_bodies
phenomena:
  - plugin: melting
    # The pan: a disk of radius 8 cm in the floor's wall layers (y in [-2 d, 0]), heating only:
    # the walls hold the fluid.
    heater: {type: cylinder, radius: 0.08, height: 0.02, translate: [0.09, -0.01, 0.09]}
    heater_walls: false
    temperature: 100
    specific_melting_energy: 1.5
writers:
  - plugin: hdf5
    fields: "phase,velocity,heat_energy,temperature,melted_at,heater"
