# A block of 39 401 particles thrown into a box, bouncing under gravity (plugin
# gravity_box). The default scene of `bash scripts/demo.sh`; open
# out/bouncing_block/particles.xdmf or particles.pvd in ParaView.
time:
  end: 2.0               # s
  dt_max: 1.0e-3         # s
  output_interval: 0.05  # s

phenomena:
  - plugin: gravity_box
    box_min: [0, 0, 0]
    box_max: [1, 1, 1]
    block_min: [0.1, 0.5, 0.1]
    block_max: [0.4, 0.9, 0.4]
    spacing: 0.01
    initial_velocity: [1.5, 0, 0.7]
    restitution: 0.8

writers:
  - plugin: hdf5
  - plugin: vtk
