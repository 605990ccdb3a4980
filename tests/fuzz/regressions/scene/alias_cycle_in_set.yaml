#set time.end=&a [*a]
time:
  end: 0.1
phenomena:
  - plugin: gravity_box
    block_min: [0.1, 0.5, 0.1]
    block_max: [0.4, 0.9, 0.4]
    spacing: 0.05
