time: {end: 0}
solids:
  - name: ball
    shape: {type: sphere, radius: 0.01}
    sampler: {plugin: sph, iterations: -4}
    spacing: 0.001
