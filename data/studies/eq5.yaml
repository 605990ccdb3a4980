# The paper's Fig. 13 (section 7, Eq. 5): a sphere, a cube and a spiky cube of equal volume
# (33.5 cm^3; surface areas 4.83 : 6.00 : 8.20 at unit volume, as in the paper) at six
# activation energies each, in water kept moving by the forcing plugin
# (data/scenes/eq5_agitated.yaml; docs/batch.md says why forcing). Meant for a GPU
# (`solvo sweep data/studies/eq5.yaml`, or --launcher slurm with resources.gpus); not
# run yet. The energies are those of the reduced study (data/studies/eq5_small.yaml) scaled
# by the particle mass (2 mm against 6 mm: 1/27); check that the largest still dissolves
# within time.end (a `not reached` row says so) before fitting with `solvo calibrate`.
scene: ../scenes/eq5_agitated.yaml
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
    from: 3.7e-6
    to: 1.85e-5
    count: 6
  - key: backend      # on the GPU; `--dry-run` checks the study anywhere
    values: [cuda]
  - key: writers      # no particle output: the measures come from dissolution.csv
    values: [[]]
measures:
  dissolution_fraction: 0.01
  remaining_at: "1, 2, 4, 8"
resources:
  jobs: 1
  gpus: 1
  cpus_per_task: 4
  time_limit: "04:00:00"
