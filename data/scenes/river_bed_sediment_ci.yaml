# The river bed with sediment, reduced (the CI variant of river_bed_sediment.yaml, run by the
# CTest app.river_bed_sediment): river_bed_ci.yaml's channel and terrain with a boulder in
# the middle of the channel that does not erode, and the `sediment` plugin, which turns
# eroded particles into grains (phase 4) carried by the flow; they settle and deposit where
# they come to rest. Mass is conserved exactly (sediment.csv).
time:
  end: 1.5
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.02
  block_min: [0, 0, 0]
  block_max: [0.4, 0.18, 0.16]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.4, 0.3, 0.16]
  periodic: x
  open_top: false     # a lid: a splash stays in
  # Each solid particle's volume is its solid's V / N, not recomputed as the bed erodes: the
  # erosion then adds a few per cent to the step (docs/erosion.md, cost).
  solid_volume: particle
solids:
  - name: terrain
    # The heightfield less the boulder that stands on it (solids may not overlap).
    shape:
      type: difference
      of:
        - &terrain {type: heightfield, size: [0.4, 0.16], height_scale: 0.08, base: -0.03,
                       seed: 7, octaves: 4, frequency: 2.5, tile: x, translate: [0.2, 0.03, 0.08]}
        - &boulder {type: box, size: [0.05, 0.16, 0.05], translate: [0.2, 0.08, 0.08]}
    sampler: grid
    spacing: 0.0159     # (1/2)^(1/3) of the water's: a grain of the bed (2000 kg/m^3) weighs what a water particle does
    density: 2000       # kg/m^3, sand and gravel
    layers:
      # The top 2.5 cm: the terrain less itself moved 2.5 cm down (a `depth` band would
      # also take the particles near the terrain's flat bottom and its sides).
      - name: soft_bed
        specific_activation_energy: 10.0
        shape:
          type: difference
          of:
            - *terrain
            - {type: heightfield, size: [0.4, 0.16], height_scale: 0.08, base: -0.03,
               seed: 7, octaves: 4, frequency: 2.5, tile: x, translate: [0.2, 0.005, 0.08]}
  - name: boulder
    shape: *boulder
    sampler: grid
    spacing: 0.0159
    density: 2600
    activation_energy: 1.0e3   # J per particle: it does not erode
phenomena:
  - plugin: forcing
    target_velocity: [0.5, 0, 0]
    relaxation_time: 0.2
  - plugin: dissolution
    specific_activation_energy: 300.0   # the rock under the soft bed
    excitation_pass: fluid   # Eq. 2 in the fluid's force pass: the cheaper one on every backend
  - plugin: sediment
    grain_diameter: 5.0e-4      # m, medium sand: settles at about 5.5 cm/s (Schiller-Naumann)
    deposit_speed: 0.05
writers:
  - {plugin: hdf5, fields: "id, phase, velocity, activation_energy, excitation, dissolved_at, deposited"}
