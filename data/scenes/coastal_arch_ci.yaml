# The coastal arch, reduced (paper Fig. 16, section 8.2; the CI variant of coastal_arch.yaml,
# checked by scripts/arch-check.py in the CTest app.coastal_arch): a rock of three horizontal
# strata, 6 cm along the flow, 9 cm high and wall to wall across a closed tank of water
# (24 x 12 x 10 cm, no free surface, no gravity: a low speed of sound keeps the time step at
# dt_max, as in eq5_agitated_small.yaml). The forcing plugin drives a jet 3 cm wide along +x
# at the height of the middle stratum ("forces are added to the fluid to keep the fluid
# active"), so the water keeps hitting the rock's upstream face there. The middle stratum is
# soft (E0 ten times lower than the others): it is eroded through along the flow while the
# top stratum stands over the opening, an arch (its feet: what is left of the middle stratum
# beside the walls at the downstream end). Measured on 2 shared CPU cores, 2026-12-24, one
# thread: 45 s for the 5 s; the middle lost 88.3 % of its particles, the top 0.6 %, the
# bottom 0.4 % (docs/figures/coastal_arch.png is this run).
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
    layers:
      - {name: bottom, height: [0, 0.033], specific_activation_energy: 7.0}
      - {name: middle, height: [0.033, 0.063], specific_activation_energy: 0.7}
      - {name: top, height: [0.063, 0.1], specific_activation_energy: 7.0}
phenomena:
  - plugin: forcing
    region: {type: box, size: [0.24, 0.03, 0.03], translate: [0.12, 0.048, 0.05]}
    target_velocity: [0.3, 0, 0]
    relaxation_time: 0.1
  - plugin: dissolution
    specific_activation_energy: 7.0   # every particle of the rock is in a layer
    # The exposure rule off, as in eq5_agitated_small.yaml: at this coarse sampling it holds
    # back the last particles of an exposed face.
    exposure: 1.5
    excitation_pass: fluid   # Eq. 2 in the fluid's force pass: the cheaper one on every backend
writers:
  - {plugin: hdf5, fields: "id, phase, body, velocity, activation_energy, excitation, dissolved_at"}
