# Fuzz targets of the loaders (docs/reliability.md). Each target is one LLVMFuzzerTestOneInput:
#   fuzz_scene       YAML text (and "#set KEY=VALUE" lines as --set) through load_scene
#   fuzz_mesh_<fmt>  a .off, .obj, .stl or .ply file through load_mesh_shape
# Every build compiles them with replay_main.cpp into fuzz_*_replay, which the suite runs on
# the seeds and on regressions/<target>/ (each crash or hang a fuzzer found). The `fuzz`
# preset (clang, SOLVO_FUZZ=ON) also links them with libFuzzer, and adds the tests
# fuzz.run.<target>, each fuzzing for SOLVO_FUZZ_SECONDS.
option(SOLVO_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
set(SOLVO_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz.run.* test fuzzes, in seconds")

set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(targets)
if(SOLVO_WITH_MESHES)
  foreach(fmt off obj stl ply)
    list(APPEND targets mesh_${fmt})
    set(sources_mesh_${fmt} fuzz_mesh.cpp fuzz_input.cpp)
    set(libs_mesh_${fmt} solvo_geometry)
    set(defs_mesh_${fmt} SOLVO_FUZZ_MESH_EXT=".${fmt}")
    set(seeds_mesh_${fmt} ${here}/seeds/mesh_${fmt})
  endforeach()
  list(APPEND seeds_mesh_off ${CMAKE_SOURCE_DIR}/tests/geometry/meshes)
endif()
list(APPEND targets scene)
set(sources_scene fuzz_scene.cpp fuzz_input.cpp)
set(libs_scene solvo_app)
set(defs_scene)
set(seeds_scene ${CMAKE_SOURCE_DIR}/data/scenes ${CMAKE_SOURCE_DIR}/tests/scenes/bad
  ${here}/seeds/scene)

if(SOLVO_FUZZ)
  add_custom_target(solvo_fuzzers)
endif()
foreach(t IN LISTS targets)
  add_executable(fuzz_${t}_replay ${sources_${t}} replay_main.cpp)
  target_link_libraries(fuzz_${t}_replay PRIVATE ${libs_${t}})
  target_compile_definitions(fuzz_${t}_replay PRIVATE ${defs_${t}})
  solvo_target_settings(fuzz_${t}_replay)
  set(inputs ${seeds_${t}})
  if(EXISTS ${here}/regressions/${t})
    list(APPEND inputs ${here}/regressions/${t})
  endif()
  add_test(NAME fuzz.replay.${t} COMMAND fuzz_${t}_replay ${inputs})
  # A hang is a finding: each input is handled in well under a second.
  set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS "fuzz" TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${here}/lsan.supp")
  if(SOLVO_FUZZ)
    add_executable(fuzz_${t} ${sources_${t}})
    target_link_libraries(fuzz_${t} PRIVATE ${libs_${t}})
    target_compile_definitions(fuzz_${t} PRIVATE ${defs_${t}})
    solvo_target_settings(fuzz_${t})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(solvo_fuzzers fuzz_${t} fuzz_${t}_replay)
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${t})
    file(MAKE_DIRECTORY ${corpus})
    add_test(NAME fuzz.run.${t} COMMAND fuzz_${t} -max_total_time=${SOLVO_FUZZ_SECONDS}
      -timeout=10 -rss_limit_mb=4096 -print_final_stats=1
      -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${t}- ${corpus} ${seeds_${t}})
    set_tests_properties(fuzz.run.${t} PROPERTIES LABELS "fuzz;fuzz_run"
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${here}/lsan.supp")
  endif()
endforeach()
