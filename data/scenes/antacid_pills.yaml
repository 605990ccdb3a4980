# Two antacid pills dropped into a glass of water (paper Fig. 14): dynamic rigid bodies that
# fall, splash in, sink (density 2000 kg/m^3), land on each other and the floor (contact
# between bodies and with the walls) and dissolve from their surfaces, releasing bubbles where
# they dissolve (bubbles, carried by the water, rising, in Brownian motion; written
# as a block of their own, particles_bubbles_*.vtp and the XDMF's `bubbles` grid).
# dissolution.csv holds each pill's remaining volume over time. antacid_pills_small.yaml is a
# coarse, short variant for CI.
time:
  end: 2.0
  dt_max: 1.0e-3
  output_interval: 0.02
fluid:
  plugin: wcsph
  spacing: 0.003
  block_min: [0, 0, 0]
  block_max: [0.08, 0.08, 0.08]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.08, 0.2, 0.08]
  open_top: true           # a glass
solids:
  - name: pill_a
    shape: {type: pill, radius: 0.0125, height: 0.006, rim: 0.002, rotate: [20, 0, 0],
            translate: [0.04, 0.095, 0.038]}
    spacing: 0.0015
    density: 2000
    motion: dynamic
  - name: pill_b
    shape: {type: pill, radius: 0.0125, height: 0.006, rim: 0.002, rotate: [0, 0, -30],
            translate: [0.042, 0.125, 0.042]}
    spacing: 0.0015
    density: 2000
    motion: dynamic
    angular_velocity: [0, 0, 2]
rigid:
  plugin: rigid_bodies
phenomena:
  - plugin: akinci2013
    surface_tension: 0.5
  - plugin: dissolution
    specific_activation_energy: 5
  - plugin: bubbles
    seed: 14
    mean_count: 2
    radius_distribution: lognormal
    radius: 1.5e-4         # median; Hadamard rise 7 cm/s
    radius_spread: 0.4
    drag_law: hadamard
    diffusion: 1.0e-6      # visual Brownian motion (Kim et al. 2010), not Stokes-Einstein
writers:
  - plugin: hdf5
  - plugin: vtk
