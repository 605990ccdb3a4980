# Sphere pour, reduced (paper section 4, Fig. 6, for regular checks): a column of water
# falls on a fixed sphere of solute and dissolves it. 17 280 fluid particles at 5 mm; the
# sphere (radius 3 cm, density 1200 kg/m^3) sampled with about 2 000 particles here and
# 5 000 in sphere_pour_small_fine.yaml; with volume mass (Eq. 4) both dissolve alike.
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.005
  block_min: [0.04, 0.10, 0.04]
  block_max: [0.16, 0.25, 0.16]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.2, 0.3, 0.2]
  open_top: false          # a lid: the splash stays in
solids:
  - name: sphere
    shape: {type: sphere, radius: 0.03, translate: [0.1, 0.05, 0.1]}
    sampler: sph
    count: 2000
    density: 1200
phenomena:
  - plugin: dissolution
    specific_activation_energy: 30   # J/kg of volume mass: the same at any resolution
writers:
  - plugin: hdf5
  - plugin: vtk
