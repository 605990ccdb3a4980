time: {end: 0}
fluid: {plugin: wcsph, spacing: 0.02, block_min: [0, 0, 0], block_max: [0.1, 0.1, 0.1]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.4, 0.4, 0.4]}
solids:
  - name: ball
    activation_energy: -1
    shape: {type: sphere, radius: 0.05, translate: [0.25, 0.2, 0.2]}
phenomena:
  - {plugin: dissolution, activation_energy: 1}
