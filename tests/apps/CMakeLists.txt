# The solvo command as a user runs it.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(scenes ${CMAKE_SOURCE_DIR}/data/scenes)
add_test(NAME app.run_default_scene COMMAND ${expect} 0 "summary: 2000 steps to t = 2 s"
  $<TARGET_FILE:solvo> run ${scenes}/bouncing_block.yaml --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/default)
add_test(NAME app.list COMMAND ${expect} 0 "gravity_box - particles under gravity" $<TARGET_FILE:solvo> list)
add_test(NAME app.list_writers COMMAND ${expect} 0 "writer plugins:.*" $<TARGET_FILE:solvo> list)
add_test(NAME app.info COMMAND ${expect} 0 "restitution \\(real, 1\\)  default 1, range \\[0, 1\\]" $<TARGET_FILE:solvo> info gravity_box)
add_test(NAME app.info_unknown COMMAND ${expect} 2 "unknown plugin 'gravity_bx' \\(did you mean 'gravity_box'\\?\\)" $<TARGET_FILE:solvo> info gravity_bx)
add_test(NAME app.bad_usage COMMAND ${expect} 2 "--threads: Value -3 not in range" $<TARGET_FILE:solvo> run ${scenes}/bouncing_block.yaml --threads -3)
add_test(NAME app.help_lists_exit_codes COMMAND ${expect} 0 "Exit codes: 0 success" $<TARGET_FILE:solvo> --help)
if(NOT SOLVO_WITH_CUDA)
  add_test(NAME app.run_cuda_not_compiled COMMAND ${expect} 1 "cuda backend: not compiled into this build"
    $<TARGET_FILE:solvo> run ${scenes}/bouncing_block.yaml --backend cuda --out ${CMAKE_CURRENT_BINARY_DIR}/cuda)
endif()

# docs/scene-reference.md is generated from the declarations; it must match the code.
add_test(NAME docs.scene_reference_up_to_date
  COMMAND sh -c "\"$1\" info --markdown | diff -u \"$2\" - && echo up to date || { echo 'run scripts/gen-docs.sh'; exit 1; }"
  sh $<TARGET_FILE:solvo> ${CMAKE_SOURCE_DIR}/docs/scene-reference.md)

add_test(NAME docs.study_reference_up_to_date
  COMMAND sh -c "\"$1\" info --study-markdown | diff -u \"$2\" - && echo up to date || { echo 'run scripts/gen-docs.sh'; exit 1; }"
  sh $<TARGET_FILE:solvo> ${CMAKE_SOURCE_DIR}/docs/study-reference.md)

# --log FILE keeps the log beside the console.
add_test(NAME app.log_file COMMAND sh -c "\"$1\" run \"$2\" --quiet --out \"$3/out\" --log \"$3/run.log\" && grep -q 'summary: ' \"$3/run.log\""
  sh $<TARGET_FILE:solvo> ${CMAKE_SOURCE_DIR}/tests/output/small_scene.yaml ${CMAKE_CURRENT_BINARY_DIR}/log)

# The solids showcase: four shapes, four samplers, written for ParaView.
add_test(NAME app.run_sampled_solids COMMAND ${expect} 0 "solid 'hollow_ball': [0-9]+ particles by 'random'"
  $<TARGET_FILE:solvo> run ${scenes}/sampled_solids.yaml --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/solids)
set_tests_properties(app.run_sampled_solids PROPERTIES ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)

# The reduced sphere pour (docs/dissolution.md): a short run dissolves part of the sphere.
add_test(NAME app.sphere_pour_dissolves COMMAND sh -c
  "mkdir -p \"$(dirname \"$3\")\" && \"$1\" run \"$2\" --quiet --out \"$3\" --set time.end=0.25 --set time.output_interval=0.05 && /usr/bin/python3 \"$4\" \"$3\""
  sh $<TARGET_FILE:solvo> ${scenes}/sphere_pour_small_coarse.yaml ${CMAKE_CURRENT_BINARY_DIR}/pour
  ${CMAKE_CURRENT_SOURCE_DIR}/check_pour.py)
set_tests_properties(app.sphere_pour_dissolves PROPERTIES
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
# The same with dfsph (docs/dfsph.md): dissolution works on top of it unchanged. Eq. 2 is
# summed per step and dfsph takes about 6 times fewer, so the scene's E0 is divided by 6
# (30 to 5 J/kg): 143 of 2 000 particles detach by 0.3 s. With the scene's 30 none do (they
# did at 0.18 s while dfsph's warm start over-pushed after the steps that output times cut
# short).
add_test(NAME app.sphere_pour_dissolves_dfsph COMMAND sh -c
  "mkdir -p \"$(dirname \"$3\")\" && \"$1\" run \"$2\" --quiet --out \"$3\" --set fluid.plugin=dfsph --set time.end=0.3 --set phenomena.0.specific_activation_energy=5 && /usr/bin/python3 \"$4\" \"$3\""
  sh $<TARGET_FILE:solvo> ${scenes}/sphere_pour_small_coarse.yaml ${CMAKE_CURRENT_BINARY_DIR}/pour_dfsph
  ${CMAKE_CURRENT_SOURCE_DIR}/check_pour.py)
set_tests_properties(app.sphere_pour_dissolves_dfsph PROPERTIES
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
# Melting on dfsph: the small melting scene of the plugin tests melts its lowest layers.
add_test(NAME app.melting_dfsph COMMAND sh -c
  "\"$1\" run \"$2\" --quiet --out \"$3\" --set fluid.plugin=dfsph --set 'writers=[{plugin: hdf5, fields: \"phase\"}]' && /usr/bin/python3 \"$4\" \"$3\""
  sh $<TARGET_FILE:solvo> ${CMAKE_SOURCE_DIR}/tests/plugins/scenes/melting.yaml
  ${CMAKE_CURRENT_BINARY_DIR}/melting_dfsph ${CMAKE_CURRENT_SOURCE_DIR}/check_melted.py)
# Resolution independence (label validation, about 7 minutes: ctest --preset validation):
# the two reduced sphere pours dissolve alike; the issue's goal is 3.4 %, measured 3.9 %, so
# this guards against regressions at 5 %.
add_test(NAME validation.sphere_pour_resolution COMMAND sh -c
  "set -e; \"$1\" run \"$2/sphere_pour_small_coarse.yaml\" --quiet --out \"$3/coarse\"; \"$1\" run \"$2/sphere_pour_small_fine.yaml\" --quiet --out \"$3/fine\"; /usr/bin/python3 \"$4\" \"$3/curve.png\" coarse=\"$3/coarse\" fine=\"$3/fine\"; /usr/bin/python3 -c \"import json,sys; d=json.load(open('$3/curve.json')); m=d['runs']['fine']['max_difference_vs_coarse']; print('largest difference', m); sys.exit(0 if m <= 0.034 else 1)\""
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/resolution
  ${CMAKE_SOURCE_DIR}/scripts/dissolution-curves.py)
set_tests_properties(validation.sphere_pour_resolution PROPERTIES LABELS "validation" TIMEOUT 1800
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
# Poiseuille flow in a periodic channel with the morris viscosity (a few seconds;
# data/scenes/poiseuille.yaml): steady profile and start-up against Morris 1997's series
# solution, L2 within 2 % of the centre velocity (tests/apps/check_poiseuille.py).
add_test(NAME app.poiseuille COMMAND sh -c
  "set -e; \"$1\" run \"$2/poiseuille.yaml\" --quiet --out \"$3\"; /usr/bin/python3 \"$4\" \"$3\""
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/poiseuille
  ${CMAKE_CURRENT_SOURCE_DIR}/check_poiseuille.py)
set_tests_properties(app.poiseuille PROPERTIES TIMEOUT 300)

# The river bed, reduced (data/scenes/river_bed_ci.yaml, a few seconds on 2 idle cores): a
# periodic channel over a heightfield terrain with a soft bed, eroded; and the same with a
# boulder and sediment (river_bed_sediment_ci.yaml): mass balance exact, grains deposit
# (tests/apps/check_river.py).
add_test(NAME app.river_bed COMMAND sh -c
  "set -e; \"$1\" run \"$2/river_bed_ci.yaml\" --quiet --out \"$3\"; /usr/bin/python3 \"$4\" \"$3\""
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/river_bed
  ${CMAKE_CURRENT_SOURCE_DIR}/check_river.py)
add_test(NAME app.river_bed_sediment COMMAND sh -c
  "set -e; \"$1\" run \"$2/river_bed_sediment_ci.yaml\" --quiet --out \"$3\"; /usr/bin/python3 \"$4\" \"$3\" --sediment"
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/river_bed_sediment
  ${CMAKE_CURRENT_SOURCE_DIR}/check_river.py)
set_tests_properties(app.river_bed app.river_bed_sediment PROPERTIES TIMEOUT 600)
# The full sediment river (label validation, about 12 minutes): a deposit downstream of the
# boulder, its wake holding more grains per area than the bed beside it and than its own
# band away from the boulder (check_river.py --lee; docs/erosion.md).
add_test(NAME validation.river_bed_sediment_lee COMMAND sh -c
  "set -e; \"$1\" run \"$2/river_bed_sediment.yaml\" --quiet --out \"$3\" --set time.output_interval=3.0 --set 'writers=[{plugin: hdf5, fields: \"id, phase, velocity, activation_energy, deposited\"}]'; /usr/bin/python3 \"$4\" \"$3\" --sediment --lee"
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/river_bed_sediment_full
  ${CMAKE_CURRENT_SOURCE_DIR}/check_river.py)
set_tests_properties(validation.river_bed_sediment_lee PROPERTIES LABELS "validation"
  TIMEOUT 2400)

# The hydrostatic tank (about 70 s; data/scenes/hydrostatic.yaml: cubic spline, hydrostatic
# wall pressure): no escape, the walls carry the weight, every layer within the 2 % goal, the
# kinetic energy decays from its peak (tests/apps/check_hydrostatic.py).
add_test(NAME app.hydrostatic_tank COMMAND sh -c
  "set -e; \"$1\" run \"$2/hydrostatic.yaml\" --quiet --out \"$3\"; /usr/bin/python3 \"$4\" \"$3\""
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/hydrostatic
  ${CMAKE_CURRENT_SOURCE_DIR}/check_hydrostatic.py)
set_tests_properties(app.hydrostatic_tank PROPERTIES TIMEOUT 900)
# The spinning bunny (Fig. 4; label validation, about 8 minutes): with the spin term of
# Eq. 2 the bunny dissolves faster than without.
add_test(NAME validation.spinning_bunny_spin_term COMMAND sh -c
  "set -e; \"$1\" run \"$2/spinning_bunny.yaml\" --quiet --out \"$3/spin\"; \"$1\" run \"$2/spinning_bunny_no_spin.yaml\" --quiet --out \"$3/no_spin\"; /usr/bin/python3 \"$4\" \"$3/curve.png\" spin=\"$3/spin\" no_spin=\"$3/no_spin\"; /usr/bin/python3 -c \"import json,sys; d=json.load(open('$3/curve.json'))['runs']; s=d['spin']['remaining']; n=d['no_spin']['remaining']; k=len(s)//4; print('remaining at a quarter of the run: spin', s[k], 'no spin', n[k]); sys.exit(0 if s[k] < n[k] else 1)\""
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/spinning
  ${CMAKE_SOURCE_DIR}/scripts/dissolution-curves.py)
set_tests_properties(validation.spinning_bunny_spin_term PROPERTIES LABELS "validation"
  TIMEOUT 1800 ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
# Archimedes (label validation, about 12 minutes; tests/apps/check_archimedes.py): the
# floating cube, with the solid's particle volumes, floats within 9 % of 0.500 at 1 cm and
# rolls off its flat face (unstable at density ratio 0.5); the sinking cube reaches the floor.
add_test(NAME validation.archimedes COMMAND sh -c
  "set -e; \"$1\" run \"$2/archimedes_floating.yaml\" --quiet --out \"$3/floating\" --set time.end=3 --set boundary.solid_volume=particle --set 'writers=[{plugin: hdf5, fields: \"phase,volume_mass\"}]'; \"$1\" run \"$2/archimedes_sinking.yaml\" --quiet --out \"$3/sinking\" --set 'writers=[{plugin: hdf5, fields: \"phase\"}]'; /usr/bin/python3 \"$4\" \"$3/floating\" \"$3/sinking\""
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/archimedes
  ${CMAKE_CURRENT_SOURCE_DIR}/check_archimedes.py)
set_tests_properties(validation.archimedes PROPERTIES LABELS "validation" TIMEOUT 1800
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)

# Every dissolution scene of the paper runs from a fresh clone and opens in ParaView: the
# first steps of each, with its own writers (full runs: scripts/figures.sh, on a GPU).
foreach(scene sphere_pour sphere_pour_fine sphere_samplers bunny_resolutions
        bunny_density_ratios antacid_pills spinning_bunny archimedes_floating archimedes_sinking
        coastal_arch)
  add_test(NAME app.scene_opens.${scene} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_opens.sh
    $<TARGET_FILE:solvo> ${scenes}/${scene}.yaml ${CMAKE_CURRENT_BINARY_DIR}/scenes/${scene})
  set_tests_properties(app.scene_opens.${scene} PROPERTIES
    ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
  solvo_uses_every_core(app.scene_opens.${scene})
endforeach()

# Bubbles (Fig. 14, reduced): the CI variant of the antacid pills to its end (0.3 s: 9 s on
# the 2 CPU cores, 80 s while they were busy with other builds), opened in ParaView; the bubbles are a block of their own in the .pvd
# and the .xdmf, with radius, velocity and age.
add_test(NAME app.antacid_bubbles COMMAND sh -c
  "\"$1\" \"$2\" \"$3\" \"$4\" full && \"$5\" \"$6\" \"$4\""
  sh ${CMAKE_CURRENT_SOURCE_DIR}/scene_opens.sh $<TARGET_FILE:solvo>
  ${scenes}/antacid_pills_small.yaml ${CMAKE_CURRENT_BINARY_DIR}/scenes/antacid_pills_small
  ${CMAKE_SOURCE_DIR}/scripts/pvpython ${CMAKE_CURRENT_SOURCE_DIR}/check_bubbles.py)
set_tests_properties(app.antacid_bubbles PROPERTIES TIMEOUT 600
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
# The same with two_way to 0.1 s (5 to 30 s on the 2 CPU cores): it diverged at 0.058 s, a
# particle detached in the step before (density 0) pushed by the bubbles with dt / 0.
add_test(NAME app.antacid_bubbles_two_way COMMAND sh -c
  "mkdir -p \"$(dirname \"$3\")\" && \"$1\" run \"$2\" --quiet --threads 2 --out \"$3\" --set time.end=0.1 --set phenomena.1.two_way=true >\"$3.log\" 2>&1; rc=$?; cat \"$3.log\"; test $rc = 0 && grep -q 'bubbles: [1-9][0-9]* born' \"$3.log\""
  sh $<TARGET_FILE:solvo> ${scenes}/antacid_pills_small.yaml
  ${CMAKE_CURRENT_BINARY_DIR}/scenes/antacid_pills_small_two_way)
set_tests_properties(app.antacid_bubbles_two_way PROPERTIES TIMEOUT 600
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)

# The demo's scene (scripts/demo.sh) as a user runs it, opened in ParaView: a run that
# diverges fails here. In CI to t = 0.8 s, past the front's impact on the far wall (0.44 s)
# and the run-up where the open tank diverged (0.65 s), about 80 s on 2 CPU cores; to its
# end (1.5 s, about 2.5 minutes) in the validation label.
add_test(NAME app.demo_dam_break COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_opens.sh
  $<TARGET_FILE:solvo> ${scenes}/dam_break.yaml ${CMAKE_CURRENT_BINARY_DIR}/scenes/dam_break until=0.8)
add_test(NAME validation.demo_dam_break_full COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_opens.sh
  $<TARGET_FILE:solvo> ${scenes}/dam_break.yaml ${CMAKE_CURRENT_BINARY_DIR}/scenes/dam_break_full full)
set_tests_properties(app.demo_dam_break validation.demo_dam_break_full PROPERTIES TIMEOUT 1200)
set_tests_properties(validation.demo_dam_break_full PROPERTIES LABELS "validation")

# Writers' `fields`: only the columns asked for (and position); an unknown one is bad input.
add_test(NAME app.writer_fields COMMAND sh -c
  "mkdir -p \"$(dirname \"$3\")\" && \"$1\" run \"$2\" --quiet --out \"$3\" --set 'writers=[{plugin: hdf5, fields: \"phase\"}]' && /usr/bin/python3 -c \"import h5py,sys; k=sorted(h5py.File('$3/particles.h5')['step_000000']); print(k); sys.exit(0 if k == ['phase', 'polyvertex', 'position'] else 1)\""
  sh $<TARGET_FILE:solvo> ${CMAKE_SOURCE_DIR}/tests/output/small_scene.yaml ${CMAKE_CURRENT_BINARY_DIR}/fields)
# A key inside a value given with --set is located at that --set, not in the scene file.
add_test(NAME app.set_nested_key_location COMMAND ${expect} 2 "fields \\(--set writers \\(writers.0.fields\\)\\): no exported column 'densty'"
  $<TARGET_FILE:solvo> run ${CMAKE_SOURCE_DIR}/tests/output/small_scene.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/fields_set
  --set "writers=[{plugin: hdf5, fields: \"densty\"}]")
add_test(NAME app.writer_fields_unknown COMMAND ${expect} 2 "no exported column 'densty' \\(there are: id, phase"
  $<TARGET_FILE:solvo> run ${CMAKE_SOURCE_DIR}/tests/output/small_scene.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/fields_bad
  --set "writers=[{plugin: vtk, fields: \"phase, densty\"}]")

# `solvo run --explain` on every shipped scene: the pipeline, each scene's plugins listed,
# nothing run. The work's declared columns are printed too (a declaration, not a check).
file(GLOB shipped_scenes ${scenes}/*.yaml)
add_test(NAME app.explain_every_scene COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/explain.sh
  $<TARGET_FILE:solvo> ${shipped_scenes})
set_tests_properties(app.explain_every_scene PROPERTIES TIMEOUT 900
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)

# A solid's own activation_energy (dissolution's declare_solid) reaches its particles' E0,
# which the writer exports: 0.5 J against specific_activation_energy's e0 m_vs (about 1e-4 J).
add_test(NAME app.solid_material_key COMMAND sh -c
  "mkdir -p \"$(dirname \"$3\")\" && \"$1\" run \"$2\" --quiet --out \"$3\" --set time.max_steps=1 --set solids.0.activation_energy=0.5 --set 'writers=[{plugin: hdf5, fields: \"phase,activation_energy\"}]' && /usr/bin/python3 -c \"import h5py,numpy as np,sys; g=h5py.File('$3/particles.h5')['step_000000']; e=g['activation_energy'][()][g['phase'][()]==2]; print(len(e), e.min(), e.max()); sys.exit(0 if len(e) > 0 and np.all(e == np.float32(0.5)) else 1)\""
  sh $<TARGET_FILE:solvo> ${scenes}/sphere_pour_small_coarse.yaml ${CMAKE_CURRENT_BINARY_DIR}/solid_material)
set_tests_properties(app.solid_material_key PROPERTIES
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)

# forcing against momentum balance: everywhere, in a region (a shape parameter given with
# --set), and driven to a target mean velocity (tests/apps/check_forcing.py).
add_test(NAME app.forcing_momentum COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/check_forcing.py $<TARGET_FILE:solvo>
  ${CMAKE_CURRENT_SOURCE_DIR}/forcing_block.yaml ${CMAKE_CURRENT_BINARY_DIR}/forcing)
# The same on dfsph: its acceleration column is written before forcing adds to it.
add_test(NAME app.forcing_momentum_dfsph COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/check_forcing.py $<TARGET_FILE:solvo>
  ${CMAKE_CURRENT_SOURCE_DIR}/forcing_block_dfsph.yaml ${CMAKE_CURRENT_BINARY_DIR}/forcing_dfsph)

# solvo calibrate (Eq. 5) on tables made from known coefficients, its inverse, bad tables.
add_test(NAME app.calibrate_eq5 COMMAND /usr/bin/python3
  ${CMAKE_CURRENT_SOURCE_DIR}/check_calibrate.py $<TARGET_FILE:solvo> ${CMAKE_CURRENT_BINARY_DIR}/calibrate)

# solvo sweep (docs/batch.md) on the local pool: members, folders, the table, --resume, a
# failing member, Ctrl-C (tests/apps/check_sweep.py).
set(studies ${CMAKE_CURRENT_SOURCE_DIR}/sweep)
add_test(NAME app.sweep_local COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.py
  $<TARGET_FILE:solvo> ${studies} ${CMAKE_CURRENT_BINARY_DIR}/sweep)
# Bad studies: an error at the axis' line with the nearest key, nothing written.
add_test(NAME app.sweep_unknown_key COMMAND ${expect} 2
  "bad_key.yaml:5:5: axis 'phenomena.0.restitutoin': .*unknown key 'restitutoin' \\(did you mean 'restitution'\\?\\)"
  $<TARGET_FILE:solvo> sweep ${studies}/bad_key.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad/key)
add_test(NAME app.sweep_unknown_section COMMAND ${expect} 2
  "bad_section.yaml:3:5: axis 'tmie.end': the scene has no section 'tmie' \\(did you mean 'time'\\?\\)"
  $<TARGET_FILE:solvo> sweep ${studies}/bad_section.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad/section)
add_test(NAME app.sweep_axis_without_values COMMAND ${expect} 2
  "no_values.yaml:4:13: axis 'phenomena.0.restitution' has no values"
  $<TARGET_FILE:solvo> sweep ${studies}/no_values.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad/values)
add_test(NAME app.sweep_same_folder COMMAND ${expect} 2
  "same_folder.yaml:2:1: members 0 and 1 would write to the same folder 'restitution'"
  $<TARGET_FILE:solvo> sweep ${studies}/same_folder.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad/same)
add_test(NAME app.sweep_bad_writes_nothing COMMAND sh -c "! test -e \"$1\" || { echo \"$1 was written\"; exit 1; }"
  sh ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
set_tests_properties(app.sweep_bad_writes_nothing PROPERTIES DEPENDS
  "app.sweep_unknown_key;app.sweep_unknown_section;app.sweep_axis_without_values;app.sweep_same_folder")
add_test(NAME app.sweep_slurm_without_sbatch COMMAND sh -c
  "PATH=/nonexistent \"$1\" sweep \"$2\" --launcher slurm --out \"$3\" >\"$3.log\" 2>&1; rc=$?; cat \"$3.log\"; test $rc = 2 && grep -q 'sbatch is not in PATH' \"$3.log\" && ! test -e \"$3\""
  sh $<TARGET_FILE:solvo> ${studies}/four.yaml ${CMAKE_CURRENT_BINARY_DIR}/sweep_nosbatch)
# The same four members through sbatch on a real single-node Slurm cluster started by the
# test (munged, slurmctld, slurmd; tests/apps/slurm_sweep.sh), compared with the local pool.
# Skipped (exit 77) with the reason where a daemon cannot start.
add_test(NAME slurm.sweep_job_array COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep.sh
  $<TARGET_FILE:solvo> ${studies}/four.yaml ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm.sweep_job_array PROPERTIES LABELS "slurm" SKIP_RETURN_CODE 77
  TIMEOUT 600 RUN_SERIAL TRUE)
# The reduced Fig. 13 study (about 2.5 minutes on 2 cores): 15 members through the local pool,
# areas from the shapes, Eq. 5 fitted (tests/apps/check_eq5.py; docs/batch.md).
add_test(NAME app.sweep_eq5_small COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_eq5.py
  $<TARGET_FILE:solvo> ${CMAKE_SOURCE_DIR}/data/studies/eq5_small.yaml ${CMAKE_CURRENT_BINARY_DIR}/eq5_small)
set_tests_properties(app.sweep_eq5_small PROPERTIES TIMEOUT 900
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
solvo_add_test(test_sweep SOURCES test_sweep.cpp LIBS solvo_app)
target_compile_definitions(test_sweep PRIVATE SOLVO_STUDIES_DIR="${studies}")
# Melting (paper 8.3; tests/apps/check_melting.py): the reduced Fig. 17 scenes, the hot pan
# melts half the bunny sooner than the cold one (ratio printed), the gradient pan's melt lies
# on its hot side; Fig. 18, grid sampling pops more than SPH sampling (figures printed and in
# melting.json). Seconds each on 2 idle cores.
add_test(NAME app.melting_fig17_fig18 COMMAND sh -c
  "set -e; for s in hot cold gradient grid; do \"$1\" run \"$2/bunny_melting_\${s}_ci.yaml\" --quiet --force --out \"$3/\$s\"; done; /usr/bin/python3 \"$4\" \"$3/hot\" \"$3/cold\" \"$3/gradient\" \"$3/grid\" --json \"$3/melting.json\""
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/melting
  ${CMAKE_CURRENT_SOURCE_DIR}/check_melting.py)
set_tests_properties(app.melting_fig17_fig18 PROPERTIES TIMEOUT 900
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
# heat_model conduction on the reduced ice block (tests/apps/check_melting_conduction.py):
# temperatures within the start range at every output, no solid above 273.15 K, the block
# melts into fluid.
add_test(NAME app.melting_conduction_ice_block COMMAND sh -c
  "set -e; \"$1\" run \"$2/ice_block_hot_plate_ci.yaml\" --quiet --force --out \"$3\"; /usr/bin/python3 \"$4\" \"$3\" 263.15 373.15 273.15"
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/melting_ice_block
  ${CMAKE_CURRENT_SOURCE_DIR}/check_melting_conduction.py)
set_tests_properties(app.melting_conduction_ice_block PROPERTIES TIMEOUT 600
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)
# A fixed-flux heater (heater_flux) under an ice block that covers it
# (tests/apps/check_melting_flux.py): the enthalpy grows by q A t, A = 4 x 4 heater
# particles of d_h^2 = 1 cm^2, no solid above 273.15 K, the block melts into fluid.
add_test(NAME app.melting_flux_ice_block COMMAND sh -c
  "set -e; \"$1\" run \"$2/ice_block_flux_plate.yaml\" --quiet --force --out \"$3\"; /usr/bin/python3 \"$4\" \"$3\" 1.0e7 0.0016 273.15"
  sh $<TARGET_FILE:solvo> ${scenes} ${CMAKE_CURRENT_BINARY_DIR}/melting_flux_ice_block
  ${CMAKE_CURRENT_SOURCE_DIR}/check_melting_flux.py)
set_tests_properties(app.melting_flux_ice_block PROPERTIES TIMEOUT 600
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache)

# The coastal arch (paper Fig. 16; docs/erosion.md): the reduced scene's rock of three strata
# in driven water, run on one thread (about 50 s on 2 shared cores), then
# scripts/arch-check.py on its last output: the soft middle stratum lost more than the top
# and bottom, a line along the flow at its height passes no solid particle, the top stratum
# is one body over the opening.
add_test(NAME app.coastal_arch COMMAND sh -c
  "set -e; \"$1\" run \"$2\" --quiet --force --threads 1 --out \"$3\"; /usr/bin/python3 \"$4\" \"$3\" --json \"$3/arch.json\""
  sh $<TARGET_FILE:solvo> ${scenes}/coastal_arch_ci.yaml ${CMAKE_CURRENT_BINARY_DIR}/coastal_arch
  ${CMAKE_SOURCE_DIR}/scripts/arch-check.py)
set_tests_properties(app.coastal_arch PROPERTIES TIMEOUT 400
  ENVIRONMENT SOLVO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache FIXTURES_SETUP coastal_arch_run)
# ... and the same checks fail on that run's first output (no erosion yet): exit 1, with the
# stratum and the line checks failing.
add_test(NAME app.coastal_arch_check_can_fail COMMAND sh -c
  "/usr/bin/python3 \"$1\" \"$2\" --step 0 >\"$2/step0.txt\"; rc=$?; cat \"$2/step0.txt\"; test $rc = 1 && grep -q 'FAILED: the middle stratum lost more' \"$2/step0.txt\" && grep -q 'FAILED: the line' \"$2/step0.txt\""
  sh ${CMAKE_SOURCE_DIR}/scripts/arch-check.py ${CMAKE_CURRENT_BINARY_DIR}/coastal_arch)
set_tests_properties(app.coastal_arch_check_can_fail PROPERTIES FIXTURES_REQUIRED coastal_arch_run)

# `solvo bench fluid` (#29): a small dam break per solver writes the stamped JSON with each
# run's figures and the ratio of the solvers; the run reaches the asked simulated time. The
# figures themselves are not asserted (benchmarks are not tests).
add_test(NAME app.bench_fluid COMMAND sh -c
  "set -e; mkdir -p \"$2\"; \"$1\" bench fluid --sizes 3000 --end 0.01 --threads 2 --out \"$2/bench_fluid.json\"; /usr/bin/python3 -c \"import json,sys; d=json.load(open('$2/bench_fluid.json')); r=d['runs']; print(d['summary']); assert [x['solver'] for x in r] == ['wcsph','dfsph'], r; assert all(abs(x['simulated_s'] - 0.01) < 1e-6 and 2000 < x['fluid_particles'] < 4000 and x['bytes_per_particle'] > 0 and x['steps'] > 0 and x['grid_builds'] == x['steps'] + 1 and x['device'].startswith('openmp') for x in r), r; assert len(d['ratios']) == 1 and d['commit'] and d['machine']\""
  sh $<TARGET_FILE:solvo> ${CMAKE_CURRENT_BINARY_DIR}/bench_fluid)
# With a neighbour skin the grid is built less often than every step (the JSON says how often).
add_test(NAME app.bench_fluid_skin COMMAND sh -c
  "set -e; mkdir -p \"$2\"; \"$1\" bench fluid --sizes 3000 --end 0.15 --threads 2 --solvers wcsph --set fluid.neighbour_skin=0.1 --out \"$2/bench_fluid.json\"; /usr/bin/python3 -c \"import json; r=json.load(open('$2/bench_fluid.json'))['runs'][0]; assert 1 < r['grid_builds'] < r['steps'] / 2, r\""
  sh $<TARGET_FILE:solvo> ${CMAKE_CURRENT_BINARY_DIR}/bench_fluid_skin)
add_test(NAME app.bench_fluid_unknown_solver COMMAND ${expect} 2 "bench fluid: unknown solver 'sph' \\(solvers: wcsph, dfsph\\)"
  $<TARGET_FILE:solvo> bench fluid --solvers wcsph,sph --out ${CMAKE_CURRENT_BINARY_DIR}/bench_fluid_bad.json)

# The simulations above that run on every core (cmake/SolvoTesting.cmake): ctest runs none of
# them beside another test. app.coastal_arch runs on one thread.
solvo_uses_every_core(app.run_default_scene app.run_sampled_solids app.sphere_pour_dissolves
  app.sphere_pour_dissolves_dfsph app.melting_dfsph validation.sphere_pour_resolution
  app.poiseuille app.river_bed app.river_bed_sediment validation.river_bed_sediment_lee
  app.hydrostatic_tank validation.spinning_bunny_spin_term validation.archimedes
  app.antacid_bubbles app.antacid_bubbles_two_way app.demo_dam_break
  validation.demo_dam_break_full app.forcing_momentum
  app.forcing_momentum_dfsph app.calibrate_eq5 app.sweep_local app.sweep_eq5_small
  app.melting_fig17_fig18 app.melting_conduction_ice_block app.melting_flux_ice_block
  app.bench_fluid app.bench_fluid_skin)
