# Test suites, one executable per source folder, every doctest case registered with ctest.
include(doctest)

function(occsim_test_suite name)
  add_executable(${name} test_main.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE doctest::doctest occsim_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE OCCSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The programs the tests start settle into a cache of the build tree, not the user's.
  doctest_discover_tests(${name} PROPERTIES ENVIRONMENT
                         OCCSIM_SETTLE_CACHE=${PROJECT_BINARY_DIR}/test-settle-cache)
endfunction()

occsim_test_suite(body_tests
  body/barter_test.cpp
  body/huston17_test.cpp
  body/body_model_test.cpp
  body/posture_test.cpp
  body/solids_test.cpp
  body/stature_mass_subject_test.cpp
  body/table_iv_test.cpp
  body/whole_body_test.cpp
)
target_link_libraries(body_tests PRIVATE occsim_body occsim_scenes)

occsim_test_suite(scenes_tests
  scenes/anthropometry_file_test.cpp
  scenes/base64_test.cpp
  scenes/packed_words_test.cpp
  scenes/bad_input_test.cpp
  scenes/airbag_scene_test.cpp
  scenes/crash_test.cpp
  scenes/free_floating_test.cpp
  scenes/huston17_scenes_test.cpp
  scenes/lifting_test.cpp
  scenes/waiter_tray_test.cpp
  scenes/walking_test.cpp
  scenes/isomme_reader_test.cpp
  scenes/haffner_pendulum_test.cpp
  scenes/kent_table_top_test.cpp
  scenes/nbdl_validation_test.cpp
  scenes/belt_landmarks_test.cpp
  scenes/scene_file_test.cpp
  scenes/initial_pose_test.cpp
  scenes/seating_test.cpp
  scenes/settled_state_file_test.cpp
  scenes/swimming_test.cpp
  scenes/t8_accelerometer_test.cpp
)
target_link_libraries(scenes_tests PRIVATE occsim_scenes occsim_app)

# The kinematic sanity checks share one set of 38 crash runs (computed on every core at once):
# one program, registered as one ctest test, so that the runs are made once and not per case.
add_executable(kinematic_sanity_tests test_main.cpp scenes/kinematic_sanity_test.cpp)
target_link_libraries(kinematic_sanity_tests PRIVATE doctest::doctest occsim_warnings
                      occsim_scenes occsim_post Threads::Threads)
target_include_directories(kinematic_sanity_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(kinematic_sanity_tests PRIVATE
                           OCCSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(kinematic_sanity "kinematic sanity of every shipped crash scene and the belted 20-64 km/h sweep")
add_test(NAME ${kinematic_sanity} COMMAND kinematic_sanity_tests)
set_tests_properties(${kinematic_sanity} PROPERTIES PROCESSORS 2)

occsim_test_suite(app_tests
  app/channels_csv_precision_test.cpp
  app/channels_csv_stream_test.cpp
  app/case_worker_test.cpp
  app/channels_npz_test.cpp
  app/float_text_test.cpp
  app/cli_test.cpp
  app/compare_test.cpp
  app/validate_test.cpp
  app/passive_moment_check_test.cpp
  app/gltf_export_test.cpp
  app/run_command_test.cpp
  app/settle_cache_test.cpp
  app/settle_test.cpp
  app/interrupt_test.cpp
  app/isomme_export_test.cpp
  app/output_failure_test.cpp
  app/states_file_test.cpp
  app/sweep_test.cpp
)
target_link_libraries(app_tests PRIVATE occsim_app nlohmann_json::nlohmann_json assimp::assimp)
# The sweep tests run the occsim program itself, as a user does.
add_dependencies(app_tests occsim)
target_compile_definitions(app_tests PRIVATE OCCSIM_BINARY="$<TARGET_FILE:occsim>")

occsim_test_suite(io_tests
  io/output_file_test.cpp
  io/shared_library_test.cpp
)
target_link_libraries(io_tests PRIVATE occsim_io ZLIB::ZLIB)

occsim_test_suite(platform_tests
  engine/bullet_platform_test.cpp
)
target_link_libraries(platform_tests PRIVATE occsim_engine PkgConfig::BULLET)

occsim_test_suite(engine_tests
  engine/contact_friction_test.cpp
  engine/contact_test.cpp
  engine/coupled_range_test.cpp
  engine/fluid_drag_test.cpp
  engine/joint_angles_test.cpp
  engine/joint_loads_test.cpp
  engine/link_drive_test.cpp
  engine/maneuver_test.cpp
  engine/periodic_spline_test.cpp
  engine/pulse_test.cpp
  engine/single_joint_test.cpp
  engine/joint_slides_test.cpp
  engine/solid_support_test.cpp
  engine/smith_kane_test.cpp
  engine/so3_test.cpp
  engine/walk_plan_test.cpp
  engine/world_test.cpp
)
target_link_libraries(engine_tests PRIVATE occsim_engine occsim_scenes)

occsim_test_suite(post_tests
  post/crash_math_test.cpp
  post/crash_report_test.cpp
  post/objective_rating_test.cpp
)
target_link_libraries(post_tests PRIVATE occsim_post)

occsim_test_suite(restraints_tests
  restraints/airbag_contact_test.cpp
  restraints/airbag_gas_test.cpp
  restraints/belt_test.cpp
  restraints/grip_test.cpp
  restraints/impactor_test.cpp
  restraints/scalar_root_test.cpp
  restraints/soft_tissue_test.cpp
)
target_link_libraries(restraints_tests PRIVATE occsim_restraints)

occsim_test_suite(render_tests
  render/fxaa_test.cpp
  render/kinematic_sequence_test.cpp
  render/mesh_test.cpp
  render/render_test.cpp
)
target_link_libraries(render_tests PRIVATE occsim_app occsim_render occsim_scenes PNG::PNG)

# The Python module with python3-pytest, and the README's example script.
if(TARGET occsim_python)
  add_test(NAME python_module
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_example_speed_sweep
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/speed_sweep.py
                   ${CMAKE_CURRENT_BINARY_DIR}/speed_sweep.png)
  set(python_test_environment
      PYTHONPATH=$<TARGET_FILE_DIR:occsim_python>
      OCCSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      OCCSIM_BINARY=$<TARGET_FILE:occsim>
      OCCSIM_SETTLE_CACHE=${PROJECT_BINARY_DIR}/test-settle-cache)
  set_tests_properties(python_module python_example_speed_sweep PROPERTIES
                       ENVIRONMENT "${python_test_environment}")
endif()

# Khronos' glTF validator on exported runs, where scripts/install_test_tools.sh installed it
# (scripts/test.sh does).
find_program(OCCSIM_NODE node)
set(gltf_validator_modules ${PROJECT_BINARY_DIR}/tools/node_modules)
if(OCCSIM_NODE AND EXISTS ${gltf_validator_modules}/gltf-validator/package.json)
  add_test(NAME gltf_validator
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/gltf_validator_test.sh
                   $<TARGET_FILE:occsim> ${OCCSIM_NODE} ${gltf_validator_modules}
                   ${CMAKE_CURRENT_BINARY_DIR}/gltf_validator_runs)
  set_tests_properties(gltf_validator PROPERTIES ENVIRONMENT
                       OCCSIM_SETTLE_CACHE=${PROJECT_BINARY_DIR}/test-settle-cache)
else()
  message(STATUS "gltf-validator is not installed (bash scripts/install_test_tools.sh): "
                 "the gltf_validator test is not registered")
endif()
