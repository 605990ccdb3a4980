time: {end: 0}
solids:
  - name: ball
    shape: sphere
    spacing: 0.1
    refine: 0.05
