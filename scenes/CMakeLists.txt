# scenes/: input files (anthropometry, scenes, joint-resistance tables), their validation, and
# the assembly of a world from a scene.
set(OCCSIM_EMBEDDED_ASSETS
  subjects/p5.toml subjects/p25.toml subjects/p50.toml subjects/p75.toml subjects/p95.toml
  joints/resistance.toml joints/huston17_spine.toml
)
set(OCCSIM_ASSET_ENTRIES "")
foreach(asset IN LISTS OCCSIM_EMBEDDED_ASSETS)
  set(path ${PROJECT_SOURCE_DIR}/assets/${asset})
  file(READ ${path} text)
  string(APPEND OCCSIM_ASSET_ENTRIES "    {\"${asset}\", R\"occsim(${text})occsim\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
endforeach()
configure_file(embedded_assets_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets_data.cpp
               @ONLY)

add_library(occsim_scenes
  anthropometry_file.cpp
  assembly.cpp
  airbag_file.cpp
  belt_file.cpp
  base64.cpp
  belt_landmarks.cpp
  builtin_subjects.cpp
  embedded_assets.cpp
  gait_file.cpp
  input_error.cpp
  isomme_data_set.cpp
  isomme_reader.cpp
  occupant_model.cpp
  packed_words.cpp
  scene_file.cpp
  scene_overrides.cpp
  scene_writer.cpp
  seating.cpp
  settled_state_file.cpp
  text_file.cpp
  tray.cpp
  toml_reader.cpp
  vehicle_file.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets_data.cpp
)
target_include_directories(occsim_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_scenes PUBLIC occsim_body occsim_engine occsim_restraints occsim_io
                      tomlplusplus::tomlplusplus
                      PRIVATE ZLIB::ZLIB occsim_warnings)
# The readers the fuzz targets reach get libFuzzer coverage; the assembly and seating search do
# not (instrumented, the seating search alone took most of a checked run's time).
set_source_files_properties(airbag_file.cpp anthropometry_file.cpp base64.cpp belt_file.cpp
                            builtin_subjects.cpp input_error.cpp isomme_reader.cpp packed_words.cpp
                            scene_file.cpp scene_overrides.cpp settled_state_file.cpp
                            text_file.cpp toml_reader.cpp vehicle_file.cpp
                            PROPERTIES COMPILE_OPTIONS "${OCCSIM_FUZZ_COVERAGE}")
