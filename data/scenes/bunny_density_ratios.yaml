# The density ratio sets the volume change (paper 6.2, Fig. 11): three bunnies of solute of
# density 500, 1000 and 2000 kg/m^3 spin at 4 rad/s in water (rho0 1000) and dissolve. A
# dissolved particle keeps its mass m_s = rho_s V / N and becomes fluid of density rho0, so it
# takes rho_s / rho0 times the volume it had: the light bunny's solute shrinks to half its
# volume, the heavy one's doubles, and the water level rises by sum (rho_s / rho0 - 1) V / A.
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.9, 0.22, 0.3]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.9, 0.3, 0.3]
  open_top: false
solids:
  - name: ratio_0_5
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.15, 0.1, 0.15]}
    spacing: 0.006
    density: 500
    motion: kinematic
    angular_velocity: [0, 4, 0]
  - name: ratio_1
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.45, 0.1, 0.15]}
    spacing: 0.006
    density: 1000
    motion: kinematic
    angular_velocity: [0, 4, 0]
  - name: ratio_2
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.75, 0.1, 0.15]}
    spacing: 0.006
    density: 2000
    motion: kinematic
    angular_velocity: [0, 4, 0]
rigid:
  plugin: rigid_bodies
phenomena:
  - plugin: dissolution
    specific_activation_energy: 5
writers:
  - plugin: hdf5
