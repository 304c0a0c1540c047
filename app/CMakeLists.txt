# app/: the occsim command. The library holds the subcommands so that tests can drive them.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot/occsim_plot.py OCCSIM_PLOT_SCRIPT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/plot/occsim_plot.py)
configure_file(plot/plot_script.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/plot_script.cpp @ONLY)
add_library(occsim_app
  body_report.cpp
  channels_csv.cpp
  channels_csv_stream.cpp
  channels_npz.cpp
  run_channels.cpp
  case_worker.cpp
  child_process.cpp
  cli.cpp
  compare_command.cpp
  comparison_files.cpp
  passive_moment_check.cpp
  curve_rating.cpp
  failure_report.cpp
  gltf_run.cpp
  guide_report.cpp
  interrupt.cpp
  isomme_export.cpp
  isomme_writer.cpp
  kinematic_sequence.cpp
  number_format.cpp
  output_memory.cpp
  plot.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/plot_script.cpp
  run_command.cpp
  run_directory.cpp
  run_log.cpp
  run_painter.cpp
  run_scenery.cpp
  settle_cache.cpp
  settle_key.cpp
  settle_command.cpp
  settle_groups.cpp
  settled_start.cpp
  simulated_scene.cpp
  states_file.cpp
  sweep.cpp
  sweep_plan.cpp
  validation.cpp
  validate_command.cpp
  video.cpp
  subject_loader.cpp
)
target_include_directories(occsim_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_app PUBLIC occsim_io occsim_scenes occsim_body occsim_post occsim_render
                             dragonbox::dragonbox
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::LIBDEFLATE
                              occsim_warnings)

# The readers of states.csv, sweep.plan, channels.csv and channels.npz, and the ISO-MME writer,
# are code the fuzz targets reach.
set_source_files_properties(states_file.cpp sweep_plan.cpp channels_csv.cpp channels_npz.cpp
                            isomme_writer.cpp
                            PROPERTIES COMPILE_OPTIONS "${OCCSIM_FUZZ_COVERAGE}")

add_executable(occsim main.cpp)
target_link_libraries(occsim PRIVATE occsim_app occsim_warnings)
# The binary lands at build/occsim so the README's commands stay short.
set_target_properties(occsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Distributed sweeps when OpenMPI is installed (mpirun -np K occsim sweep ...).
find_package(MPI COMPONENTS CXX QUIET)
# OpenMPI is loaded only by sweeps under mpirun: the MPI code is a module (app/mpi_module.h).
if(MPI_CXX_FOUND)
  add_library(occsim_mpi MODULE mpi_module.cpp)
  target_include_directories(occsim_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(occsim_mpi PRIVATE MPI::MPI_CXX occsim_warnings)
  add_dependencies(occsim_app occsim_mpi)
  target_sources(occsim_app PRIVATE sweep_mpi.cpp)
  target_compile_definitions(occsim_app PRIVATE OCCSIM_WITH_MPI)
  set_source_files_properties(sweep_mpi.cpp PROPERTIES COMPILE_DEFINITIONS
                              OCCSIM_MPI_MODULE="$<TARGET_FILE:occsim_mpi>")
endif()
