# fuzz/: libFuzzer targets, built in the checked build with clang (scripts/fuzz.sh).
foreach(target scene_fuzzer anthropometry_fuzzer pulse_table_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE occsim_scenes occsim_engine occsim_body occsim_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
