# dissolution + sediment: a water column at 1 cm breaks over a bed of soft rock (grid-sampled,
# 2650 kg/m^3) with a low activation energy; the eroded particles become grains carried by the
# flow, and some settle back on the bed (test_sediment: the mass balance at every step, run
# without the writer; restart.bit_exact_sediment: a restart while grains are suspended).
time:
  end: 0.25
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0.03, 0]
  block_max: [0.06, 0.13, 0.04]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.2, 0.15, 0.04]
  open_top: false          # a lid: the splash stays in
solids:
  - name: bed
    shape: {type: box, size: [0.2, 0.03, 0.04], translate: [0.1, 0.015, 0.02]}
    sampler: grid
    spacing: 0.01
    density: 2650
    cache: false
phenomena:
  - plugin: dissolution
    specific_activation_energy: 0.5
    exposure: 1.0            # the bed touches the side walls of the thin tank: phi_s is high
  - plugin: sediment
    grain_diameter: 2.0e-4
    deposit_speed: 0.05
    deposit_delay: 0.02
writers:
  - plugin: hdf5
  - plugin: vtk
