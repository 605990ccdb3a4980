# Sphere pour (paper section 4, Fig. 6): a column of about 100 000 fluid particles falls on a
# fixed sphere of solute sampled with 8 538 particles, with Akinci 2013 surface tension, and
# dissolves it. sphere_pour_fine.yaml samples the same sphere with 22 274 particles; with
# volume mass (Eq. 4) and an activation energy per kilogram both dissolve alike. This is also
# the sphere-pour benchmark (bench/sphere_pour.sh). The reduced pair sphere_pour_small_*.yaml
# runs the same setup in minutes on a laptop.
time:
  end: 1.0
  dt_max: 5.0e-4
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.0036
  block_min: [0.03, 0.12, 0.03]
  block_max: [0.17, 0.38, 0.17]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.2, 0.4, 0.2]
  open_top: false          # a lid: the splash stays in
solids:
  - name: sphere
    shape: {type: sphere, radius: 0.03, translate: [0.1, 0.05, 0.1]}
    sampler: sph
    count: 8538
    density: 1200
phenomena:
  - plugin: akinci2013
    surface_tension: 0.5
  - plugin: dissolution
    specific_activation_energy: 30   # J/kg of volume mass: the same at any resolution
writers:
  - plugin: hdf5
  - plugin: vtk
