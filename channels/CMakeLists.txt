# channels/: the time histories a run records (Channels) and the scalar results reported from
# them (SummaryValue): what the engine writes and post-processing reads.
add_library(occsim_channels channels.cpp huge_pages.cpp)
target_include_directories(occsim_channels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_channels PRIVATE occsim_warnings)
