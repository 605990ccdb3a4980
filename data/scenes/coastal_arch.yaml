# The coastal arch (paper Fig. 16, section 8.2): a rock of three horizontal strata, 6 cm along
# the flow, 9 cm high and wall to wall across a closed tank of water (24 x 12 x 10 cm, no free
# surface, no gravity: a low speed of sound keeps the time step at dt_max, as in
# eq5_agitated.yaml), sampled at 3 mm in water at 6 mm. The forcing plugin drives a jet 3 cm
# wide along +x at the height of the middle stratum ("forces are added to the fluid to keep
# the fluid active"), so the water keeps hitting the rock's upstream face there. The middle
# stratum is soft (E0 per kilogram ten times lower than the others): it is eroded through
# along the flow while the top stratum stands over the opening, an arch. Strata by height
# bands (docs/erosion.md); coastal_arch_ci.yaml is the same rock at 5 mm in water at 1 cm,
# checked in CI by scripts/arch-check.py. Open out/coastal_arch/particles.xdmf in ParaView
# and colour the solid by activation_energy to see the strata. Measured on 2 shared CPU
# cores, 2026-12-24, one thread: 35 560 particles, 486 s for the 6 s; scripts/arch-check.py:
# the middle lost 98.0 %, the top 2.3 %, the bottom 1.6 %, the line through is clear from
# t = 5 s, the top stratum one body over it.
time:
  end: 6.0
  dt_max: 1.0e-3
  output_interval: 0.2
fluid:
  plugin: wcsph
  spacing: 0.006
  block_min: [0.003, 0.003, 0.003]
  block_max: [0.237, 0.117, 0.097]
  gravity: [0, 0, 0]
  speed_of_sound: 3     # m/s: ten times the driven speed
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.24, 0.12, 0.10]
  open_top: false
solids:
  - name: rock
    # Off the floor and the side walls by half a spacing of the reduced scene.
    shape: {type: box, size: [0.06, 0.09, 0.095], translate: [0.12, 0.0475, 0.05]}
    spacing: 0.003
    density: 2300       # kg/m^3, a sandstone
    sampler: grid
    # Strata by height bands; E0 per kilogram of solid, the same rock as the reduced scene's.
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
    exposure: 1.5     # as in the reduced scene
    excitation_pass: fluid   # Eq. 2 in the fluid's force pass: the cheaper one on every backend
writers:
  - {plugin: hdf5}
