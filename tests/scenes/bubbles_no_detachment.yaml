# bubbles in a scene where nothing detaches particles: it runs, with a warning at start that
# names the bubbles' block (scene_warning.bubbles_without_detachment).
time: {end: 0.002}
fluid: {plugin: wcsph, spacing: 0.02, block_min: [0, 0, 0], block_max: [0.1, 0.1, 0.1]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.2, 0.2, 0.2]}
phenomena:
  - plugin: bubbles
    mean_count: 2
