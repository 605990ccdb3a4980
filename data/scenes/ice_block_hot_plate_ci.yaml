# An ice block on a hot plate with heat_model conduction (plugin melting, docs/melting.md),
# reduced for regular checks (ice_block_hot_plate.yaml is the full scene). A 6 cm block of
# ice at -10 C (263.15 K) rests on a plate at 100 C set into the container's floor; heat
# conducts from the plate into the ice (Cleary & Monaghan 1999), warms it to 0 C, melts it
# by enthalpy (334 kJ/kg absorbed at 273.15 K), and the melt water carries its temperature.
# Time-lapse: every conductivity is 1000 times the real one (ice 2.2, water 0.6, steel 50
# W/(m K)), so conduction runs 1000 times faster than in life while the water flows at its
# own pace; a second here is about 17 minutes of real melting.
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.03, 0.02, 0.03]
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
    heater: {type: cylinder, radius: 0.06, height: 0.02, translate: [0.08, -0.01, 0.08]}
    heater_walls: false
    temperature: 373.15
    heater_conductivity: 50000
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
    fields: "phase,velocity,temperature,enthalpy,melted_at,heater"
