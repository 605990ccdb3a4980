# The river bed (paper Fig. 15, section 8.2): water driven along a periodic channel over a
# procedural terrain that it erodes; eroded particles become water and are shown in red
# (ParaView: solvo's "Select phase: dissolved"; paraview/views/river_bed.py). The channel,
# 0.8 m long and 0.32 m wide, repeats along x (akinci2012 `periodic: x`: the water that leaves
# downstream comes back upstream) and has side walls and a floor; the forcing plugin keeps
# the water's mean velocity at 0.5 m/s. The terrain is a heightfield of tiled Perlin noise
# (its two ends match across the seam) with a soft bed of 2.5 cm over hard rock. Water at
# 1 cm (about 33 000 particles), terrain at 7.9 mm (2000 kg/m^3: a bed particle weighs what a
# water particle does). river_bed_ci.yaml is the reduced scene that CI runs.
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
    shape: &terrain {type: heightfield, size: [0.8, 0.32], height_scale: 0.08, base: -0.03,
                     seed: 7, octaves: 5, frequency: 3, tile: x, translate: [0.4, 0.03, 0.16]}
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
phenomena:
  - plugin: forcing
    target_velocity: [0.5, 0, 0]
    relaxation_time: 0.2
  - plugin: dissolution
    specific_activation_energy: 300.0   # the rock under the soft bed
    excitation_pass: fluid   # Eq. 2 in the fluid's force pass: the cheaper one on every backend
writers:
  - {plugin: hdf5, fields: "id, phase, velocity, activation_energy, excitation, dissolved_at"}
