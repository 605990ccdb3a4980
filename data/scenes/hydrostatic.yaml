# Hydrostatic tank: water 0.2 m deep at rest in a 0.2 x 0.3 x 0.2 m tank settles to
# p(y) = rho0 g (H - y). 20 x 20 x 20 = 8 000 fluid particles at 1 cm. The cubic spline with
# the walls' pressure extrapolated hydrostatically from each fluid particle: every 2 cm layer
# within 1 % of rho0 g H (docs/validation.md); the paper's Müller kernels with Akinci's wall
# term leave the floor layer 37 % high.
# Set up as the check runs it (tests/apps/check_hydrostatic.py, scripts/validate.sh): 2 s,
# outputs every 4 ms, a tenth of the tank's acoustic period (about 4 H / c = 0.04 s): the
# pressure rings, and outputs far apart sample the ringing, not its mean (at 0.1 s they read
# 70 % high). Only the columns the check needs.
time:
  end: 2.0
  dt_max: 1.0e-3
  output_interval: 0.004
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.2, 0.2, 0.2]
  alpha: 0.05
  kernel: cubic_spline
  wall_pressure: hydrostatic
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.2, 0.3, 0.2]
writers:
  - plugin: hdf5
    fields: "phase, pressure, velocity, mass, boundary_force"
