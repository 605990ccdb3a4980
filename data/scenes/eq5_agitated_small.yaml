# A solid in agitated water, reduced (the base scene of data/studies/eq5_small.yaml, the
# paper's section 7, Fig. 13): a fixed solid of 33.5 cm^3 near the floor of a closed tank
# filled with water (1 300 particles at 12 mm, no gravity: no free surface and no
# hydrostatic load, so a low speed of sound keeps the time step at dt_max). The forcing
# plugin drives the top band of water along +x, so that the tank turns over in one steady
# vortex whose return flow passes the solid. Forcing keeps the water moving for as long as the
# run lasts, the same for every shape (a stirrer or a spinning solid would add a moving body
# whose effect changes with the shape), so that every solid dissolves completely.
time:
  end: 6.0
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.012
  block_min: [0.006, 0.006, 0.006]
  block_max: [0.154, 0.114, 0.114]
  gravity: [0, 0, 0]
  speed_of_sound: 3     # m/s: ten times the driven speed
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.16, 0.12, 0.12]
  open_top: false
solids:
  - name: solid
    shape: {type: sphere, radius: 0.02, translate: [0.08, 0.055, 0.06]}
    spacing: 0.006
    density: 1200
phenomena:
  - plugin: forcing
    region: {type: box, size: [0.16, 0.04, 0.12], translate: [0.08, 0.10, 0.06]}
    target_velocity: [0.3, 0, 0]
    relaxation_time: 0.1
  - plugin: dissolution
    activation_energy: 3.0e-4
    # The exposure rule off: at this coarse sampling (6 mm solid, a 24 mm kernel) the last
    # 7 to 9 % of a solid never passes it (measured on 2026-12-24: the remaining fraction
    # stays at 0.07 for seconds), so the 1 % dissolution time is never reached.
    exposure: 1.5
writers: []
