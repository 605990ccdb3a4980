time: {end: 0.3, dt_max: 5.0e-4, output_interval: 0.1}
fluid: {plugin: wcsph, spacing: 0.0036, block_min: [0, 0, 0], block_max: [0.1224, 0.108, 0.1224]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.1224, 0.15, 0.1224]}
solids:
  - name: sphere
    shape: {type: sphere, radius: 0.03, translate: [0.0612, 0.05, 0.0612]}
    sampler: sph
    count: 8538
    density: 1200
writers:
  - plugin: hdf5
