# Benchmarks: programs that print figures (Google Benchmark), never run as tests.
add_executable(body_benchmark body_benchmark.cpp)
target_link_libraries(body_benchmark PRIVATE occsim_body occsim_scenes benchmark::benchmark
                      occsim_warnings)

add_executable(engine_benchmark engine_benchmark.cpp)
target_link_libraries(engine_benchmark PRIVATE occsim_engine occsim_post occsim_scenes benchmark::benchmark
                      occsim_warnings)
target_compile_definitions(engine_benchmark PRIVATE OCCSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(render_benchmark render_benchmark.cpp)
target_link_libraries(render_benchmark PRIVATE occsim_app occsim_render benchmark::benchmark
                      occsim_warnings)
target_compile_definitions(render_benchmark PRIVATE OCCSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(sweep_benchmark sweep_benchmark.cpp)
target_link_libraries(sweep_benchmark PRIVATE nlohmann_json::nlohmann_json occsim_warnings)
add_dependencies(sweep_benchmark occsim)
target_compile_definitions(sweep_benchmark PRIVATE OCCSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           OCCSIM_BINARY="$<TARGET_FILE:occsim>")

add_executable(float_text_check float_text_check.cpp)
target_link_libraries(float_text_check PRIVATE dragonbox::dragonbox Threads::Threads
                      occsim_warnings)
target_include_directories(float_text_check PRIVATE ${PROJECT_SOURCE_DIR})
