# Poiseuille flow (Morris, Fox & Zhu 1997, section 4): water between two plates 1 mm apart,
# periodic along x and z, driven by a body force F = 1e-4 m/s^2 along x from rest. The
# steady profile is u(y) = F y (L - y) / (2 nu), 1.25e-5 m/s at the centre (Re = 0.0125);
# the start-up follows a sine series (tests/apps/check_poiseuille.py). 20 particles across,
# 720 fluid particles; 1 s of flow in a few seconds on 2 CPU cores.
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
