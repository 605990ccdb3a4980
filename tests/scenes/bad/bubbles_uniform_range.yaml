time: {end: 0}
fluid: {plugin: wcsph, spacing: 0.02, block_min: [0, 0, 0], block_max: [0.1, 0.1, 0.1]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.4, 0.4, 0.4]}
phenomena:
  - plugin: bubbles
    radius_distribution: uniform
    radius_min: 3.0e-4
    radius_max: 1.0e-4
