time: {end: 0}
solids:
  - name: ball
    spacing: 0.01
    activation_energy: 1.0
    shape: {type: sphere, radius: 0.05}
