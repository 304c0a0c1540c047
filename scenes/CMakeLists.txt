# scenes/: input files (anthropometry now; scene files with the engine) and their validation.
set(OCCSIM_SUBJECTS p5 p25 p50 p75 p95)
set(OCCSIM_SUBJECT_ENTRIES "")
foreach(subject IN LISTS OCCSIM_SUBJECTS)
  set(path ${PROJECT_SOURCE_DIR}/assets/subjects/${subject}.toml)
  file(READ ${path} text)
  string(APPEND OCCSIM_SUBJECT_ENTRIES "    {\"${subject}\", R\"occsim(${text})occsim\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
endforeach()
configure_file(builtin_subjects_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_subjects_data.cpp
               @ONLY)

add_library(occsim_scenes
  anthropometry_file.cpp
  builtin_subjects.cpp
  input_error.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_subjects_data.cpp
)
target_include_directories(occsim_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_scenes PUBLIC occsim_body PRIVATE tomlplusplus::tomlplusplus
                      occsim_warnings)
