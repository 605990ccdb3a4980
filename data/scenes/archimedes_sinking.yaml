# Archimedes check (sinking): the cube of archimedes_floating.yaml at 1500 kg/m^3 (density
# ratio 1.5, no dissolution) dropped onto water sinks to the floor.
time:
  end: 2.0
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.3, 0.15, 0.3]
  alpha: 0.05
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.3, 0.3, 0.3]
  # The solid's own volumes V / N for its particles' Psi: eq. 4's, the default, come out too
  # large on its outer layer and lift the body (docs/validation.md, "Archimedes").
  solid_volume: particle
solids:
  - name: cube
    shape: {type: box, size: [0.08, 0.08, 0.08], translate: [0.15, 0.2, 0.15]}
    # Offset half a spacing: 16 x 16 x 16 particles whose cubes tile the 8 cm exactly (a lattice
    # through the centre fits only 15 layers inside, a 7.5 cm body).
    sampler: {plugin: grid, offset: [0.5, 0.5, 0.5]}
    spacing: 0.005
    density: 1500
    motion: dynamic
rigid:
  plugin: rigid_bodies
writers:
  - plugin: hdf5
