# The paper's Fig. 13 (section 7, Eq. 5), reduced for CI (about 2 minutes on 2 cores): a
# sphere, a cube and a spiky cube of equal volume (33.5 cm^3; surface areas 4.83 : 6.00 : 8.20
# at unit volume) at five activation energies each, in water kept moving by the forcing
# plugin (data/scenes/eq5_agitated_small.yaml). `solvo calibrate results.csv` fits Eq. 5 to
# the table. It tests the tool chain, not the paper's area term: the fluid's kernel support
# (24 mm) exceeds the sphere's radius (20 mm), so the whole solid is excited at once and the
# fit finds no area effect (docs/batch.md). The full study is data/studies/eq5.yaml.
scene: ../scenes/eq5_agitated_small.yaml
member_folder: "{shape}_e{activation_energy}"
axes:
  - key: solids.0.shape
    name: shape
    labels: "sphere, cube, spiky_cube"
    values:
      - {type: sphere, radius: 0.02, translate: [0.08, 0.055, 0.06]}
      - {type: box, size: [0.032240, 0.032240, 0.032240], translate: [0.08, 0.055, 0.06]}
      - {type: spiky_cube, volume: 3.3510e-5, translate: [0.08, 0.055, 0.06]}
  - key: phenomena.1.activation_energy
    name: activation_energy
    from: 1.0e-4
    to: 5.0e-4
    count: 5
measures:
  dissolution_fraction: 0.01
  remaining_at: "1, 2, 3"
resources:
  jobs: 2
