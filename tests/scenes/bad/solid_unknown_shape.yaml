time: {end: 0}
solids:
  - name: blob
    shape: {type: spehre, radius: 0.01}
    spacing: 0.001
