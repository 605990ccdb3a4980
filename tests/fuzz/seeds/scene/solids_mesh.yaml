#set solids.0.spacing=0.05
time: {end: 0.1}
fluid:
  plugin: gravity_box
  block_min: [0.1, 0.5, 0.1]
  block_max: [0.4, 0.9, 0.4]
  spacing: 0.05
solids:
  - name: cube
    shape: {type: mesh, file: cube.off, scale: 0.1}
    spacing: 0.02
