# Sediment (docs/sediment.md): a water column breaks over a bed of soft sandstone
# (2650 kg/m^3) and erodes its top; with the `sediment` plugin the eroded particles are not
# dissolved into the water but kept as grains (phase 4) of 0.2 mm, carried by the flow
# (Schiller-Naumann drag, buoyancy, gravity), and where the water has calmed they settle
# back on the bed and deposit as solid again (`deposited` 1). sediment.csv holds the mass
# balance (solid + suspended + deposited = initial, exactly). 8 000 fluid particles at
# 5 mm; about 2 minutes on 2 CPU cores.
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.005
  block_min: [0, 0.03, 0]
  block_max: [0.1, 0.13, 0.04]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.2, 0.2, 0.04]
  open_top: false          # a lid: the splash stays in
solids:
  - name: bed
    shape: {type: box, size: [0.2, 0.03, 0.04], translate: [0.1, 0.015, 0.02]}
    sampler: grid
    spacing: 0.005
    density: 2650
phenomena:
  - plugin: dissolution
    specific_activation_energy: 5
    exposure: 1.0            # the bed touches the side walls of the narrow tank: phi_s is high
  - plugin: sediment
    grain_diameter: 2.0e-4
    drag_law: schiller_naumann
    deposit_speed: 0.02
    deposit_delay: 0.05
writers:
  - plugin: hdf5
  - plugin: vtk
