# Solids sampled for a look in ParaView: the paper's shapes side by side, each with another
# sampler (section 5). Nothing moves: the run writes the initial state and ends.
#   solvo run data/scenes/sampled_solids.yaml     ->  out/sampled_solids/solids.{xdmf,pvd}
# Colour by `body` to tell the solids apart, by `volume_mass` to see Eq. 4.
time:
  end: 0
solids:
  - name: antacid_pill            # Fig. 14: a tablet, 25 mm across
    shape: {type: pill, radius: 0.0125, height: 0.006, rim: 0.002, translate: [-0.04, 0, 0]}
    sampler: {plugin: sph, seed: 1}
    spacing: 0.0008
    density: 2000
  - name: spiky_cube              # Fig. 13: area 8.2 at unit volume, here 8 cm^3
    shape: {type: spiky_cube, volume: 8.0e-6, rotate: [0, 30, 0]}
    sampler: poisson
    spacing: 0.0008
  - name: torus
    shape: {type: torus, major_radius: 0.01, minor_radius: 0.004, translate: [0.04, 0, 0], rotate: [90, 0, 0]}
    sampler: grid
    spacing: 0.0008
  - name: hollow_ball             # CSG: a ball with a ball cut out off-centre
    shape:
      type: difference
      translate: [0, 0, 0.04]
      of:
        - {type: sphere, radius: 0.012}
        - {type: sphere, radius: 0.006, translate: [0.004, 0, 0]}
    sampler: random
    spacing: 0.0008
writers:
  - {plugin: hdf5, file: solids}
  - {plugin: vtk, file: solids}
