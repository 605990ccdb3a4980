# A heightfield whose file is not a grayscale PNG / a 2-D array: an error at the file's key.
time: {end: 0}
fluid: {plugin: wcsph, spacing: 0.02, block_min: [0, 0, 0], block_max: [0.1, 0.1, 0.1]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.4, 0.4, 0.4]}
solids:
  - name: terrain
    shape: {type: heightfield, file: terrain_3d.npy, size: [0.2, 0.2], height_scale: 0.05}
