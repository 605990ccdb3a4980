# A heightfield of zero size: an error at the key.
time: {end: 0}
fluid: {plugin: wcsph, spacing: 0.02, block_min: [0, 0, 0], block_max: [0.1, 0.1, 0.1]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.4, 0.4, 0.4]}
solids:
  - name: terrain
    shape:
      type: heightfield
      size: [0.2, 0]
      seed: 4
