# Three members, of which the second puts its fluid outside the container: the scene loads,
# the set-up fails, and the member is recorded as failed with its log; the others complete.
scene: ../forcing_block.yaml
axes:
  - key: fluid.block_max
    name: block_max
    values: [[0.2, 0.2, 0.2], [0.5, 0.2, 0.2], [0.15, 0.2, 0.2]]
  - key: time.max_steps
    values: [5]
measures:
  surface_area: false
