# engine/: the articulated body in Bullet (btMultiBody), force elements, simulation, recording.
add_library(occsim_engine
  articulated_step.cpp
  articulation.cpp
  collider_shape.cpp
  contact.cpp
  csv_table.cpp
  fluid_drag.cpp
  fluid_drag_field.cpp
  gait_cycle.cpp
  joint_drive.cpp
  initial_pose.cpp
  joint_angles.cpp
  joint_axis_inertia.cpp
  joint_resistance.cpp
  erect_stance.cpp
  link_drive.cpp
  maneuver.cpp
  passive_joints.cpp
  joint_slides.cpp
  periodic_spline.cpp
  pulse.cpp
  recorder.cpp
  maneuver_summary.cpp
  settled_state.cpp
  simulation.cpp
  smith_kane.cpp
  seated_pose.cpp
  section_load.cpp
  self_contact.cpp
  so3.cpp
  solid_support.cpp
  uniform_field.cpp
  walk_plan.cpp
  walking_ground.cpp
  whole_body_motion.cpp
  world.cpp
)
target_include_directories(occsim_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_engine PUBLIC occsim_body occsim_channels Eigen3::Eigen PRIVATE PkgConfig::BULLET
                      occsim_warnings)
# The pulse table and CSV table readers are parsers the fuzz targets reach (see the top-level CMakeLists.txt).
set_source_files_properties(pulse.cpp csv_table.cpp PROPERTIES COMPILE_OPTIONS "${OCCSIM_FUZZ_COVERAGE}")
