#set time.end=0.2
#set phenomena.0.spacing=0.04
#set phenomena.0.block_min=[0.1, 0.4, 0.1]
time:
  end: 0.1
phenomena:
  - plugin: gravity_box
    block_min: [0.1, 0.5, 0.1]
    block_max: [0.4, 0.9, 0.4]
    spacing: 0.05
