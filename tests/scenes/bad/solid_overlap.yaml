time: {end: 0}
solids:
  - name: first
    shape: {type: sphere, radius: 0.01}
    sampler: grid
    spacing: 0.002
  - name: second
    shape: {type: sphere, radius: 0.01, translate: [0.005, 0, 0]}
    sampler: grid
    spacing: 0.002
