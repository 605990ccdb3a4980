# Every scene error reported as FILE:LINE:COL: message, exit code 2, nothing written.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_error.sh)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad)
function(scene_error name file regex)
  add_test(NAME scene_error.${name} COMMAND ${check} $<TARGET_FILE:solvo> ${bad}/${file} "${regex}" ${ARGN})
  set_tests_properties(scene_error.${name} PROPERTIES LABELS "scene")
endfunction()
scene_error(unknown_key unknown_key.yaml
  "unknown_key.yaml:8:5: plugin 'gravity_box': unknown key 'restitutoin' \\(did you mean 'restitution'\\?\\)")
scene_error(wrong_type wrong_type.yaml
  "wrong_type.yaml:7:5: plugin 'gravity_box': 'spacing' expects a real, got 'fine'")
scene_error(out_of_range out_of_range.yaml
  "out_of_range.yaml:8:5: plugin 'gravity_box': value 1.5 of 'restitution' is out of range \\[0, 1\\]")
scene_error(missing_required missing_required.yaml
  "missing_required.yaml:4:5: plugin 'gravity_box': missing required key 'spacing'")
scene_error(unknown_plugin unknown_plugin.yaml
  "unknown_plugin.yaml:4:13: unknown phenomenon plugin 'gravity_bx' \\(did you mean 'gravity_box'\\?\\); registered phenomenon plugins: akinci2013, bubbles, dissolution, forcing, gravity_box, melting")
scene_error(duplicate_key duplicate_key.yaml
  "duplicate_key.yaml:8:5: duplicate key 'spacing' \\(first at line 7\\)")
scene_error(malformed malformed.yaml "malformed.yaml:[0-9]+:[0-9]+: malformed YAML")
scene_error(unknown_section unknown_section.yaml
  "unknown_section.yaml:3:1: unknown section 'phenomenon' \\(did you mean 'phenomena'\\?\\)")
scene_error(all_errors_at_once many_errors.yaml "4 errors")
scene_error(all_errors_at_once_lines many_errors.yaml
  "many_errors.yaml:2:3: time: value -1 of 'end' is out of range")
# ... and in file order: the first error printed is the one on line 2.
add_test(NAME scene_error.in_file_order COMMAND sh -c
  "\"$1\" validate \"$2\" 2>&1 | grep -m1 'many_errors.yaml:[0-9]' | grep -q 'many_errors.yaml:2:3:'"
  sh $<TARGET_FILE:solvo> ${bad}/many_errors.yaml)
set_tests_properties(scene_error.in_file_order PROPERTIES LABELS "scene")
scene_error(writer_parameter bad_writer.yaml
  "bad_writer.yaml:10:5: plugin 'hdf5': value 11 of 'compression' is out of range \\[0, 9\\]")
scene_error(plugin_rejects plugin_rejects.yaml
  "plugin_rejects.yaml:4:13: gravity_box: the block \\[block_min, block_max\\] must lie inside the box")
scene_error(missing_file does_not_exist.yaml "does_not_exist.yaml: no such scene file")
scene_error(set_unknown_key valid.yaml
  "--set time.edn: time: unknown key 'edn' \\(did you mean 'end'\\?\\)" --set time.edn=1)
scene_error(set_bad_value valid.yaml
  "--set phenomena.0.restitution: plugin 'gravity_box': value 2 of 'restitution'" --set phenomena.0.restitution=2)
scene_error(set_bad_index valid.yaml "'3' is not an index of the list at 'phenomena'" --set phenomena.3.spacing=1)
# NaN and infinity, in YAML's spelling, strtod's, or past the range of a double (1e400).
scene_error(not_finite_real not_finite.yaml
  "not_finite.yaml:7:5: plugin 'gravity_box': 'spacing' must be a finite real, got '.nan' \\(NaN or infinity\\)")
scene_error(not_finite_vec3 not_finite.yaml
  "not_finite.yaml:5:5: plugin 'gravity_box': 'block_min' must be a finite real, got '1e400' \\(NaN or infinity\\) at position 1")
scene_error(set_not_finite valid.yaml
  "--set time.end: time: 'end' must be a finite real, got 'inf'" --set time.end=inf)
scene_error(set_not_finite_vec3 valid.yaml
  "--set phenomena.0.block_max: plugin 'gravity_box': 'block_max' must be a finite real, got '-.inf' \\(NaN or infinity\\) at position 2"
  "--set" "phenomena.0.block_max=[0.4, 0.9, -.inf]")
# YAML aliases that would make the tree a graph with a cycle (yaml-cpp allows it).
scene_error(alias_cycle alias_cycle.yaml
  "alias_cycle.yaml:[0-9]+:[0-9]+: an alias refers to a node that contains it")
scene_error(bad_backend valid.yaml "scene.*backend|'backend' must be one of: openmp, cuda" --set backend=gpu)

add_test(NAME scene.validate_valid COMMAND ${CMAKE_SOURCE_DIR}/tests/apps/expect.sh 0
  "valid.yaml: valid; 1 plugin\\(s\\): gravity_box" $<TARGET_FILE:solvo> validate ${bad}/valid.yaml)
add_test(NAME scene.validate_invalid COMMAND ${CMAKE_SOURCE_DIR}/tests/apps/expect.sh 2
  "unknown key 'restitutoin'" $<TARGET_FILE:solvo> validate ${bad}/unknown_key.yaml)
add_test(NAME scene.relative_output_folder COMMAND ${CMAKE_SOURCE_DIR}/tests/apps/expect.sh 0
  "output to ${bad}/results" $<TARGET_FILE:solvo> validate ${bad}/valid_with_folder.yaml)
set_tests_properties(scene.validate_valid scene.validate_invalid scene.relative_output_folder
  PROPERTIES LABELS "scene")

# Solids: shapes, samplers and their checks at load and set-up time.
scene_error(solid_unknown_shape solid_unknown_shape.yaml
  "solid_unknown_shape.yaml:4:19: unknown shape type 'spehre' \\(did you mean 'sphere'\\?\\)")
scene_error(solid_bad_sampler solid_bad_sampler.yaml
  "solid_bad_sampler.yaml:5:28: sampler 'sph': value -4 of 'iterations' is out of range")
scene_error(solid_overlap solid_overlap.yaml "solid 'second' \\(.*solid_overlap.yaml:7:5\\): overlaps solid 'first'")
scene_error(solid_no_spacing solid_no_spacing.yaml "solid 'ball' .*: give 'spacing' or 'count'")
# One error for one mistake: refine given as a number, not a block.
scene_error(solid_refine_scalar solid_refine_scalar.yaml
  "solid_refine_scalar.yaml:6:13: refine is a mapping")
scene_error(solid_mesh_missing solid_mesh_missing.yaml
  "solid_mesh_missing.yaml:4:25: shape 'mesh': 'file': no such file .*no_such_bunny.off")
scene_error(dissolution_two_energies dissolution_two_energies.yaml
  "dissolution_two_energies.yaml:5:13: dissolution: give exactly one of activation_energy")
scene_error(dissolution_exposure_support dissolution_two_energies.yaml
  "dissolution: exposure_support must be 0 .* \\(--set phenomena.0.exposure_support\\)"
  --set phenomena.0.specific_activation_energy=0 --set phenomena.0.exposure_support=0.5)
# Material keys of a solid belong to the plugin that declares them (declare_solid).
scene_error(solid_key_of_unused_plugin solid_key_of_unused_plugin.yaml
  "solid_key_of_unused_plugin.yaml:5:5: solid: 'activation_energy' is a key of plugin 'dissolution', which this scene does not use")
scene_error(solid_material_out_of_range solid_material_out_of_range.yaml
  "solid_material_out_of_range.yaml:6:5: solid \\(plugin 'dissolution'\\): value -1 of 'activation_energy' is out of range")
# A shape parameter of a plugin is read like a solid's shape, with the same errors.
scene_error(forcing_bad_region forcing_bad_region.yaml
  "forcing_bad_region.yaml:6:20: unknown shape type 'sphre' \\(did you mean 'sphere'\\?\\)")
# bubbles: negative radius, diffusion and mean count and an unknown drag law, all at once;
# a uniform radius law with its range upside down; no phenomenon that detaches: a warning.
scene_error(bubbles_bad_values bubbles_bad.yaml
  "bubbles_bad.yaml:6:5: plugin 'bubbles': value -0.0001 of 'radius' is out of range")
scene_error(bubbles_bad_drag_law bubbles_bad.yaml
  "bubbles_bad.yaml:9:5: plugin 'bubbles': 'drag_law' must be one of: stokes, hadamard, constant, none; got 'oseen'")
scene_error(bubbles_bad_all bubbles_bad.yaml "4 errors")
scene_error(bubbles_uniform_range bubbles_uniform_range.yaml
  "bubbles: radius_distribution uniform needs 0 < radius_min <= radius_max \\(.*bubbles_uniform_range.yaml:7:5\\)")
add_test(NAME scene_warning.bubbles_without_detachment COMMAND sh -c
  "\"$1\" run \"$2\" --quiet --out \"$3\" 2>&1 | grep -q 'bubbles_no_detachment.yaml:8:5: bubbles: no phenomenon of the scene detaches particles'"
  sh $<TARGET_FILE:solvo> ${CMAKE_CURRENT_SOURCE_DIR}/bubbles_no_detachment.yaml
  ${CMAKE_CURRENT_BINARY_DIR}/bubbles_no_detachment)
set_tests_properties(scene_warning.bubbles_without_detachment PROPERTIES LABELS "scene")
# melting: a pan with no heater particles, a temperature table not increasing in time,
# negative temperatures (a constant, a table entry, a gradient that takes the pan below 0),
# a melting temperature with heat_model eq6.
scene_error(melting_no_heater melting_no_heater.yaml
  "melting: the heater shape holds no heater particle .*melting_no_heater.yaml:11:5")
scene_error(melting_table_not_increasing melting_table.yaml
  "melting_table.yaml:10:13: melting: temperature_table entry 2 '1 80': times must increase strictly.*melting_table.yaml:13:5")
scene_error(melting_table_negative melting_table.yaml
  "temperature_table entry 1 '1 -3': the temperature -3 K is negative.*--set phenomena.0.temperature_table"
  --set "phenomena.0.temperature_table=0 20, 1 -3")
scene_error(melting_temperature_negative melting_table.yaml
  "--set phenomena.0.temperature: plugin 'melting': value -5 of 'temperature' is out of range"
  --set phenomena.0.temperature_table= --set phenomena.0.temperature=-5)
scene_error(melting_gradient_negative melting_table.yaml
  "melting: with this temperature_gradient the pan's temperature falls to -[0-9.]+ K.*--set phenomena.0.temperature_gradient"
  --set phenomena.0.temperature_table= "--set" "phenomena.0.temperature_gradient=[3000, 0, 0]")
scene_error(melting_eq6_temperature melting_eq6_temperature.yaml
  "melting_eq6_temperature.yaml:10:13: melting: melting_temperature has no meaning with heat_model eq6.*melting_eq6_temperature.yaml:13:5")
# heat_model conduction: negative conductivity, heat capacity, latent heat (plugin and solid).
scene_error(melting_negative_conductivity melting_table.yaml
  "--set phenomena.0.conductivity: plugin 'melting': value -1 of 'conductivity' is out of range"
  --set phenomena.0.temperature_table= --set phenomena.0.heat_model=conduction --set phenomena.0.conductivity=-1)
scene_error(melting_negative_heat_capacity melting_table.yaml
  "value -5 of 'fluid_heat_capacity' is out of range"
  --set phenomena.0.temperature_table= --set phenomena.0.heat_model=conduction --set phenomena.0.fluid_heat_capacity=-5)
scene_error(melting_negative_latent_heat melting_table.yaml
  "solid \\(plugin 'melting'\\): value -3 of 'latent_heat' is out of range"
  --set phenomena.0.temperature_table= --set phenomena.0.heat_model=conduction --set solids.0.latent_heat=-3)
scene_error(melting_start_above_melting melting_table.yaml
  "melting: initial_temperature lies above melting_temperature"
  --set phenomena.0.temperature_table= --set phenomena.0.heat_model=conduction --set phenomena.0.initial_temperature=300)
# Fixed-flux heaters: a negative heater_flux, heater_flux with heat_model eq6, heater_flux
# with a set temperature (here the file's temperature_table).
scene_error(melting_flux_negative melting_flux_negative.yaml
  "melting_flux_negative.yaml:15:5: plugin 'melting': value -5 of 'heater_flux' is out of range")
scene_error(melting_eq6_flux melting_eq6_flux.yaml
  "melting_eq6_flux.yaml:11:13: melting: heater_flux has no meaning with heat_model eq6.*melting_eq6_flux.yaml:14:5")
scene_error(melting_flux_with_temperature melting_table.yaml
  "melting_table.yaml:10:13: melting: temperature_table has no meaning with heater_flux.*melting_table.yaml:13:5"
  --set phenomena.0.heat_model=conduction --set phenomena.0.heater_flux=1000)
# Periodic channels: an unknown axis, an axis shorter than 2 h, one that is not a whole
# number of spacings, a lid across a periodic y.
scene_error(periodic_axis periodic_channel.yaml
  "periodic_channel.yaml:[0-9]+:[0-9]+: akinci2012: periodic takes the axes x, y and z" --set boundary.periodic=xw)
scene_error(periodic_short periodic_channel.yaml
  "akinci2012: the periodic axis x \\(.*periodic_channel.yaml:20:3\\) is 0.0001 m long, shorter than two support radii"
  --set boundary.box_max=[1.0e-4,1.0e-3,3.0e-4] --set fluid.block_max=[1.0e-4,1.0e-3,3.0e-4])
scene_error(periodic_spacings periodic_channel.yaml
  "akinci2012: the periodic axis x .* not a whole number of spacings" --set boundary.box_max=[3.1e-4,1.0e-3,3.0e-4])
scene_error(periodic_lid periodic_channel.yaml
  "akinci2012: a lid \\(open_top: false\\) is a wall across the periodic axis y" --set boundary.periodic=xy)
# heightfield terrain: an RGB PNG, a 3-D .npy, a missing file, a zero size: each at its key.
if(SOLVO_WITH_TERRAIN)
  scene_error(heightfield_rgb heightfield_rgb.yaml
    "heightfield_rgb.yaml:7:32: shape 'heightfield': 'file': heightfield '.*terrain_rgb.png': not a grayscale PNG \\(it is RGB\\)")
  scene_error(heightfield_3d heightfield_3d.yaml
    "heightfield_3d.yaml:7:32: shape 'heightfield': 'file': .*needs a 2-D array, this one has 3 dimensions")
  scene_error(heightfield_missing heightfield_missing.yaml
    "heightfield_missing.yaml:6:32: shape 'heightfield': 'file': no such file .*no_such_terrain.png")
  scene_error(heightfield_size heightfield_size.yaml
    "heightfield_size.yaml:9:7: shape 'heightfield': value 0 of 'size' is out of range \\(0, inf\\)")
endif()
# Every shipped scene loads and checks (solvo validate: parameters, shapes, plugins).
add_test(NAME scene.shipped_scenes_validate COMMAND sh -c
  "rc=0; for f in \"$2\"/*.yaml; do \"$1\" validate \"$f\" >/dev/null || { echo \"FAIL: $f\"; rc=1; }; done; exit $rc"
  sh $<TARGET_FILE:solvo> ${CMAKE_SOURCE_DIR}/data/scenes)
set_tests_properties(scene.shipped_scenes_validate PROPERTIES LABELS "scene" TIMEOUT 300)
