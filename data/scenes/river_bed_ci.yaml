# The river bed, reduced (paper Fig. 15, section 8.2; the CI variant of river_bed.yaml, run by
# the CTest app.river_bed): water driven along a periodic channel over a procedural terrain
# that it erodes. The channel repeats along x (akinci2012 `periodic: x`: the water that leaves
# downstream comes back upstream), has side walls across z and a floor. The terrain is a
# heightfield of tiled Perlin noise (its two ends match across the seam) with two strata by
# depth below its own surface: 2.5 cm of soft bed over hard rock. Water at 2 cm, the terrain
# at 1.59 cm (a bed particle weighs what a water particle does); 3 s on 2 CPU cores.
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
    shape: &terrain {type: heightfield, size: [0.4, 0.16], height_scale: 0.08, base: -0.03,
                     seed: 7, octaves: 4, frequency: 2.5, tile: x, translate: [0.2, 0.03, 0.08]}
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
phenomena:
  - plugin: forcing
    target_velocity: [0.5, 0, 0]
    relaxation_time: 0.2
  - plugin: dissolution
    specific_activation_energy: 300.0   # the rock under the soft bed
    excitation_pass: fluid   # Eq. 2 in the fluid's force pass: the cheaper one on every backend
writers:
  - {plugin: hdf5, fields: "id, phase, velocity, activation_energy, excitation, dissolved_at"}
