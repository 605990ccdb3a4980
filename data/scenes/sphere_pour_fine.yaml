# Sphere pour, fine (paper Fig. 6): sphere_pour.yaml with the sphere sampled by 22 274
# particles instead of 8 538; the remaining-volume curves of the two are compared in
# docs/validation.md (paper: 3.4 % of the sphere's volume apart at most).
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
    count: 22274
    density: 1200
phenomena:
  - plugin: akinci2013
    surface_tension: 0.5
  - plugin: dissolution
    specific_activation_energy: 30   # J/kg of volume mass: the same at any resolution
writers:
  - plugin: hdf5
  - plugin: vtk
