# Sampling resolution independence (paper Fig. 5): four bunnies of solute spin at 4 rad/s in
# still water, as in the spinning bunny of Fig. 4, and dissolve. With volume mass (Eq. 4) and
# an activation energy per kilogram the first three dissolve alike although sampled at 6 mm,
# at 4 mm, and non-homogeneously (6 mm below, 4 mm in the upper half); the fourth is the
# non-homogeneous bunny with one E0 per particle, as earlier methods do (Fig. 5d): its finely
# sampled half dissolves at another rate. dissolution.csv in the output folder holds the
# remaining volume of each bunny over time (scripts/figures.sh plots it).
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.6, 0.22, 0.6]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.6, 0.3, 0.6]
  open_top: false
solids:
  - name: coarse
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.15, 0.1, 0.15]}
    spacing: 0.006
    density: 1100
    motion: kinematic
    angular_velocity: [0, 4, 0]
  - name: fine
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.45, 0.1, 0.15]}
    spacing: 0.004
    density: 1100
    motion: kinematic
    angular_velocity: [0, 4, 0]
  - name: mixed
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.15, 0.1, 0.45]}
    spacing: 0.006
    refine: {shape: {type: box, size: [0.3, 0.2, 0.3], translate: [0.15, 0.2, 0.45]},
             spacing: 0.004}
    density: 1100
    motion: kinematic
    angular_velocity: [0, 4, 0]
  - name: mixed_per_particle
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.45, 0.1, 0.45]}
    spacing: 0.006
    refine: {shape: {type: box, size: [0.3, 0.2, 0.3], translate: [0.45, 0.2, 0.45]},
             spacing: 0.004}
    density: 1100
    activation_energy: 1.2e-3   # J per particle: e0 m_vs of the 6 mm bunny (5 J/kg x 2.4e-4 kg)
    motion: kinematic
    angular_velocity: [0, 4, 0]
rigid:
  plugin: rigid_bodies
phenomena:
  - plugin: dissolution
    specific_activation_energy: 5
writers:
  - plugin: hdf5
