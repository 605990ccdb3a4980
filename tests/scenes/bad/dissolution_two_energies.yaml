time: {end: 0.1}
fluid: {plugin: wcsph, spacing: 0.01, block_min: [0, 0, 0], block_max: [0.05, 0.05, 0.05]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.2, 0.2, 0.2]}
phenomena:
  - plugin: dissolution
    activation_energy: 1.0e-3
    specific_activation_energy: 30
