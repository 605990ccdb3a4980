# A solid in agitated water (the base scene of data/studies/eq5.yaml, the paper's section 7,
# Fig. 13): a fixed solid of 33.5 cm^3 in a closed tank filled with water (about 35 000
# particles at 4 mm; the solid at 2 mm, about 4 200 particles), no gravity (no free surface,
# no hydrostatic load, so a low speed of sound keeps the time step long). The forcing plugin
# drives the top band of water along +x, so that the tank turns over in one steady vortex
# whose return flow passes the solid; forcing keeps the water moving for as long as the run
# lasts and is the same for every shape. data/scenes/eq5_agitated_small.yaml is the reduced
# scene at 12 mm / 6 mm. Meant for a GPU; not run yet.
time:
  end: 12.0
  dt_max: 1.0e-3
  output_interval: 0.01
fluid:
  plugin: wcsph
  spacing: 0.004
  block_min: [0.002, 0.002, 0.002]
  block_max: [0.158, 0.118, 0.118]
  gravity: [0, 0, 0]
  speed_of_sound: 3     # m/s: ten times the driven speed
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.16, 0.12, 0.12]
  open_top: false
solids:
  - name: solid
    shape: {type: sphere, radius: 0.02, translate: [0.08, 0.055, 0.06]}
    spacing: 0.002
    density: 1200
phenomena:
  - plugin: forcing
    region: {type: box, size: [0.16, 0.04, 0.12], translate: [0.08, 0.10, 0.06]}
    target_velocity: [0.3, 0, 0]
    relaxation_time: 0.1
  - plugin: dissolution
    activation_energy: 1.1e-5
writers:
  - {plugin: hdf5, fields: "phase"}
