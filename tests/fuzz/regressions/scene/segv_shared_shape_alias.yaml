# One shape, anchored once and used again through an alias inside a difference: reading the
# first use added a key to the shared node, and the second use crashed in yaml-cpp.
time: {end: 0.01}
fluid: {plugin: wcsph, spacing: 0.05, block_min: [0, 0, 0], block_max: [0.2, 0.2, 0.2]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.4, 0.4, 0.4]}
solids:
  - name: block
    shape: &block {type: box, size: [0.1, 0.1, 0.1], translate: [0.3, 0.05, 0.3]}
    spacing: 0.05
    layers:
      - name: top
        specific_activation_energy: 1
        shape: {type: difference, of: [*block, {type: box, size: [0.1, 0.1, 0.1], translate: [0.3, 0.03, 0.3]}]}
phenomena:
  - {plugin: dissolution, specific_activation_energy: 10}
