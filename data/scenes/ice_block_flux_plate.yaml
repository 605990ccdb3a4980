# An ice block on a fixed-flux heater (plugin melting, heat_model conduction, heater_flux;
# docs/melting.md). A 6 cm block of ice at -10 C (263.15 K) rests on the container's floor,
# over a plate set into it that feeds a fixed heat flux q = 10 MW/m^2 into whatever touches
# it instead of holding a temperature; the other walls are adiabatic. The plate holds 4 x 2 x 4
# heater particles at the fluid's 1 cm (the lattice takes floor(size / d_h) points per axis):
# its top face emits over A = 16 d_h^2 = 16 cm^2, q A = 16 kW. The block covers the plate, so
# the whole top face stays in contact: the enthalpy of ice and melt water grows by q A t
# (tests/apps/check_melting_flux.py). Time-lapse as ice_block_hot_plate.yaml (every
# conductivity 1000 times the real one), and a flux to melt the bottom rows in half a second.
time:
  end: 0.5
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0.13, 0, 0.13]
  block_max: [0.15, 0.02, 0.15]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.16, 0.14, 0.16]
  open_top: false
  solid_volume: particle
solids:
  - name: ice
    shape: {type: box, size: [0.06, 0.06, 0.06], translate: [0.08, 0.03, 0.08]}
    sampler: sph
    spacing: 0.008
    density: 917
    motion: dynamic
rigid:
  plugin: rigid_bodies
phenomena:
  - plugin: melting
    heat_model: conduction
    heater: {type: box, size: [0.0405, 0.0205, 0.0405], translate: [0.08, -0.01025, 0.08]}
    heater_walls: false
    heater_flux: 1.0e7
    melting_temperature: 273.15
    latent_heat: 334000
    conductivity: 2200
    heat_capacity: 2100
    initial_temperature: 263.15
    fluid_conductivity: 600
    fluid_heat_capacity: 4186
    fluid_temperature: 293.15
writers:
  - plugin: hdf5
    fields: "phase,velocity,temperature,enthalpy,melted_at,heater,mass"
