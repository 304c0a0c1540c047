# body/: Hanavan's personalized body model. Pure C++ and Eigen: no Bullet, no file formats.
add_library(occsim_body
  anthropometry.cpp
  barter.cpp
  body_model.cpp
  hanavan_design.cpp
  huston_design.cpp
  huston_tables.cpp
  model_kind.cpp
  named_postures.cpp
  posture.cpp
  segment.cpp
  solid_samples.cpp
  solids.cpp
  stature_mass_subject.cpp
  table_iv.cpp
  thoracic_spine.cpp
  tray_posture.cpp
  whole_body.cpp
)
target_include_directories(occsim_body PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_body PUBLIC Eigen3::Eigen PRIVATE occsim_warnings)
target_compile_options(occsim_body PRIVATE ${OCCSIM_FUZZ_COVERAGE})
