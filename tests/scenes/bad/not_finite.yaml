time:
  end: 0.1
phenomena:
  - plugin: gravity_box
    block_min: [0.1, 1e400, 0.1]
    block_max: [0.4, 0.9, 0.4]
    spacing: .nan
