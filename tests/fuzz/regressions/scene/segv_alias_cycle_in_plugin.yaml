# The paper's spinning bunny (Fig. 4): a bunny of solute turns at 4 rad/s in still water and
# (spinning_bunny_no_spin.yaml). The Stanford bunny comes from Debian's libcgal-demo; the
# build extracts it into build/cpu/data/meshes (scripts/test.sh or demo.sh builds it).
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.05
fluid:
  plugin: wcsph
  spacing: 0.01
  block_min: [0, 0, 0]
  block_max: [0.3, 0.22, 0.3]
boundary:
  plugin: akinci2012
  box_min: [0, 0, 0]
  box_max: [0.3, 0.3, 0.3]
  open_top: false
solids:
  - name: bunny
    shape: {type: mesh, file: ../../build/cpu/data/meshes/bunny00.off, scale: 0.13,
            translate: [0.15, 0.1, 0.15]}
    sampler: sph
    spacing: 0.006
    density: 1100
    motion: kinematic
    angular_velocity: [0, 4, 0]
rigid:
  plugin: &a [*a]
phenomena:
  - plugin: dissolution
    specific_activation_energy: 5
    spin: true
writers:
  - plugin: hdf5
