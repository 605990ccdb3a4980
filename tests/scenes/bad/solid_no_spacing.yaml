time: {end: 0}
solids:
  - name: ball
    shape: sphere
