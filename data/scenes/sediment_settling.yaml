# Sediment (docs/sediment.md): a water column breaks over a bed of soft sandstone
# (2650 kg/m^3) and erodes its top. With the `sediment` plugin the eroded particles are not
# dissolved into the water but kept as grains (phase 4) of 0.2 mm, carried by the flow
# (Schiller-Naumann drag, buoyancy, gravity); where they come to rest on the bed they deposit
# as solid again (`deposited` 1). sediment.csv holds the mass balance (solid + suspended +
# deposited = initial, exactly). 780 fluid particles at 7.5 mm, 405 in the bed; 1 s is
# 5412 steps, about 2 minutes on 2 shared CPU cores (by then 198 grains suspended, 20
# deposited, 2026-12-24).
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.0075
  block_min: [0, 0.03, 0]
  block_max: [0.1, 0.13, 0.04]
  alpha: 0.1               # damped: the water calms within the run, and grains settle
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.2, 0.2, 0.04]
  open_top: false          # a lid: the splash stays in
solids:
  - name: bed
    shape: {type: box, size: [0.2, 0.03, 0.04], translate: [0.1, 0.015, 0.02]}
    sampler: grid
    spacing: 0.0075
    density: 2650
phenomena:
  - plugin: dissolution
    specific_activation_energy: 10
    exposure: 1.0            # the bed touches the side walls of the narrow tank: phi_s is high
  - plugin: sediment
    grain_diameter: 2.0e-4
    drag_law: schiller_naumann
    deposit_speed: 0.05
    deposit_delay: 0.05
writers:
  - plugin: hdf5
  - plugin: vtk
