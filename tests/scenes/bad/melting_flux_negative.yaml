# A fixed-flux heater with a negative flux (heater_flux is the heat into the solid, W/m^2).
time: {end: 0.01}
fluid: {plugin: wcsph, spacing: 0.01, block_min: [0, 0, 0], block_max: [0.03, 0.03, 0.03]}
boundary: {plugin: akinci2012, box_min: [0, 0, 0], box_max: [0.2, 0.2, 0.2]}
solids:
  - name: ice
    shape: {type: sphere, radius: 0.03, translate: [0.1, 0.05, 0.1]}
    sampler: grid
    spacing: 0.01
phenomena:
  - plugin: melting
    heat_model: conduction
    heater: {type: cylinder, radius: 0.05, height: 0.02, translate: [0.1, -0.01, 0.1]}
    heater_walls: false
    heater_flux: -5
