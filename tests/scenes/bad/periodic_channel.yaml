# A periodic channel for the periodic-axis errors (tests/scenes/CMakeLists.txt sets keys).
time:
  end: 0.99
  dt_max: 1.0e-3
  output_interval: 0.0225
fluid:
  plugin: wcsph
  spacing: 5.0e-5
  block_min: [0, 0, 0]
  block_max: [3.0e-4, 1.0e-3, 3.0e-4]
  kernel: cubic_spline
  viscosity_model: morris
  viscosity: 1.0e-6
  speed_of_sound: 1.0e-3
  gravity: [1.0e-4, 0, 0]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [3.0e-4, 1.0e-3, 3.0e-4]
  periodic: xz
  open_top: false
  contain: false
writers:
  - plugin: hdf5
    fields: "phase, velocity"
