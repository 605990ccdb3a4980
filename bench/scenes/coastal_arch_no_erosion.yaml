# data/scenes/coastal_arch_ci.yaml without erosion (no dissolution, no strata): the same
# rock, tank and forced jet, the baseline of bench/erosion_cost.sh.
time:
  end: 5.0
  dt_max: 1.0e-3
  output_interval: 0.5
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0.005, 0.005, 0.005]
  block_max: [0.235, 0.115, 0.095]
  gravity: [0, 0, 0]
  speed_of_sound: 3     # m/s: ten times the driven speed
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.24, 0.12, 0.10]
  open_top: false
solids:
  - name: rock
    # Half a solid spacing off the floor and the side walls.
    shape: {type: box, size: [0.06, 0.09, 0.095], translate: [0.12, 0.0475, 0.05]}
    spacing: 0.005
    density: 2300       # kg/m^3, a sandstone
    sampler: grid
    # Strata by height bands (docs/erosion.md); E0 per kilogram of solid, so that the full
    # scene at a finer sampling has the same rock.
phenomena:
  - plugin: forcing
    region: {type: box, size: [0.24, 0.03, 0.03], translate: [0.12, 0.048, 0.05]}
    target_velocity: [0.3, 0, 0]
    relaxation_time: 0.1
writers:
  - {plugin: hdf5, fields: "id, phase, body, velocity, activation_energy, excitation, dissolved_at"}
