time: {end: 0}
solids:
  - name: rabbit
    shape: {type: mesh, file: no_such_bunny.off}
    spacing: 0.01
