# Benchmark scene of bench/periodic.sh: a 0.504 x 0.2 x 0.504 m layer of water at 8 mm
# (63 x 25 x 63 = 99 225 fluid particles) in a 0.504 x 0.4 x 0.504 m box, driven along x by a
# body force; the script runs it as a closed box and as a channel periodic along x and z.
time:
  end: 10
  dt_max: 1.0e-3
  output_interval: 1
fluid:
  plugin: wcsph
  spacing: 0.008
  block_min: [0, 0, 0]
  block_max: [0.504, 0.2, 0.504]
  viscosity_model: morris
  viscosity: 1.0e-6
  gravity: [0.5, -9.81, 0]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.504, 0.4, 0.504]
  periodic: ""
