# Dam break with dfsph (docs/dfsph.md): dam_break.yaml's 0.4 x 0.8 x 0.4 m water column
# collapsing in a closed 1.6 x 1 x 0.4 m tank, 20 x 40 x 20 = 16 000 fluid particles at 2 cm,
# with the divergence-free solver instead of wcsph (akinci2012 walls). Its time step follows
# the flow (cfl d / |v|max, at most dt_max) instead of a speed of sound.
time:
  end: 1.5
  dt_max: 5.0e-3    # dam_break.yaml's 1 ms would bound dfsph's step while the column is slow
  output_interval: 0.02
fluid:
  plugin: dfsph
  spacing: 0.02
  block_min: [0, 0, 0]
  block_max: [0.4, 0.8, 0.4]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [1.6, 1.0, 0.4]
  # A lid: where the front hits the far wall (t = 0.44 s) the water runs up it at 9-10 m/s,
  # over the 1 m wall of an open tank (the divergence guard stopped the run at t = 0.65 s;
  # docs/validation.md, "Dam break: the demo scene").
  open_top: false
writers:
  - plugin: hdf5
  - plugin: vtk
