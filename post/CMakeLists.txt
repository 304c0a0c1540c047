# post/: post-processing on recorded channels only (SAE J211 filters, injury criteria, the crash
# report, the ISO/TS 18571 objective rating); it knows nothing of the engine.
add_library(occsim_post
  cfc_filter.cpp
  crash_report.cpp
  head_response.cpp
  injury_criteria.cpp
  objective_rating.cpp
)
target_include_directories(occsim_post PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_post PUBLIC occsim_channels PRIVATE occsim_warnings)
