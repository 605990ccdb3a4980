time:
  end: 0.1
phenomena:
  - plugin: gravity_box
    block_min: &corner [0.1, 0.5, *corner]
    block_max: [0.4, 0.9, 0.4]
    spacing: 0.05
