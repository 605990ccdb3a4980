# Antacid pills, reduced (Fig. 14, for CI): the scene of antacid_pills.yaml at a coarse
# resolution (5 mm water, 2.5 mm pills), the pills dropped from just above the water and a
# lower activation energy, so that they splash in, dissolve and release bubbles within 0.3 s. The bubbles
# are written as a block of their own (particles_bubbles_*.vtp, the XDMF's `bubbles` grid).
time:
  end: 0.3
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.005
  block_min: [0, 0, 0]
  block_max: [0.08, 0.08, 0.08]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.08, 0.15, 0.08]
  open_top: true
solids:
  - name: pill_a
    shape: {type: pill, radius: 0.0125, height: 0.006, rim: 0.002, rotate: [20, 0, 0],
            translate: [0.04, 0.092, 0.038]}
    spacing: 0.0025
    density: 2000
    motion: dynamic
  - name: pill_b
    shape: {type: pill, radius: 0.0125, height: 0.006, rim: 0.002, rotate: [0, 0, -30],
            translate: [0.042, 0.115, 0.042]}
    spacing: 0.0025
    density: 2000
    motion: dynamic
rigid:
  plugin: rigid_bodies
phenomena:
  - plugin: dissolution
    specific_activation_energy: 1
  - plugin: bubbles
    seed: 14
    mean_count: 2
    radius_distribution: lognormal
    radius: 1.5e-4
    radius_spread: 0.4
    drag_law: hadamard
    diffusion: 1.0e-6
writers:
  - plugin: hdf5
  - plugin: vtk
