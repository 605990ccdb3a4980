time: {end: 0}
fluid: {plugin: wcsph, spacing: 0.02, block_min: [0, 0, 0], block_max: [0.1, 0.1, 0.1]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.4, 0.4, 0.4]}
phenomena:
  - plugin: bubbles
    radius: -1.0e-4
    diffusion: -1
    mean_count: -0.5
    drag_law: oseen
