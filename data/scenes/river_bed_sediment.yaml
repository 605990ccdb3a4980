# The river bed with sediment (beyond the paper, which ignores "sediment carried and
# relocated"): river_bed.yaml's channel and terrain with a boulder in the middle of the
# channel that does not erode, and the `sediment` plugin, which turns eroded particles into
# grains (phase 4, in red) carried by the flow; they settle and deposit where they come to
# rest. Solid + suspended + deposited mass stays the initial solid's exactly (sediment.csv).
# river_bed_sediment_ci.yaml is the reduced scene that CI runs.
time:
  end: 3.0
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.8, 0.2, 0.32]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.8, 0.4, 0.32]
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
        - &terrain {type: heightfield, size: [0.8, 0.32], height_scale: 0.08, base: -0.03,
                       seed: 7, octaves: 5, frequency: 3, tile: x, translate: [0.4, 0.03, 0.16]}
        - &boulder {type: box, size: [0.08, 0.24, 0.08], translate: [0.4, 0.12, 0.16]}
    sampler: grid
    spacing: 0.00794    # (1/2)^(1/3) of the water's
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
            - {type: heightfield, size: [0.8, 0.32], height_scale: 0.08, base: -0.03,
               seed: 7, octaves: 5, frequency: 3, tile: x, translate: [0.4, 0.005, 0.16]}
  - name: boulder
    shape: *boulder
    sampler: grid
    spacing: 0.00794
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
