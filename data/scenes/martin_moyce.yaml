# Martin & Moyce (1952) collapse of a water column: width a = 0.05715 m, height 2a, in a
# tank 8a long (free-slip walls). Compare the surge front Z = x / a against
# T = t sqrt(2 g / a) with data/validation/martin_moyce_1952_surge_front.csv
# (scripts/validate-martin-moyce.py). T = 3 is t = 0.162 s. Spacing a / 10: 10 x 20 x 4.
time:
  end: 0.2
  dt_max: 1.0e-3
  output_interval: 0.005
fluid:
  plugin: wcsph
  spacing: 0.005715
  block_min: [0, 0, 0]
  block_max: [0.05715, 0.1143, 0.02286]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.4572, 0.1714, 0.02286]
writers:
  - plugin: hdf5
