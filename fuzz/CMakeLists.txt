# fuzz/: libFuzzer targets, built in the checked build with clang (scripts/fuzz.sh), one per
# parser of user or run-folder files: scenes, anthropometry, pulse tables, states.csv, sweep.plan
# (with --param), --set overrides, settled states, ISO-MME data sets, channels.csv and
# channels.npz.
foreach(target scene_fuzzer set_fuzzer anthropometry_fuzzer pulse_table_fuzzer
        settled_state_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE occsim_scenes occsim_engine occsim_body occsim_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
foreach(target states_fuzzer sweep_plan_fuzzer isomme_fuzzer channels_csv_fuzzer
        channels_npz_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE occsim_app occsim_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
