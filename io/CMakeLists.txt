# io/: whole files read from and written to the file system, every failure carrying the path and
# the operating system's reason. The only code that opens files for the program's inputs and
# outputs (the libraries below it receive bytes; assimp reads the mesh files itself).
add_library(occsim_io
  input_file.cpp
  output_error.cpp
  output_file.cpp
  process_memory.cpp
  shared_library.cpp
)
target_include_directories(occsim_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_io PRIVATE ${CMAKE_DL_LIBS} occsim_warnings)
target_compile_options(occsim_io PRIVATE ${OCCSIM_FUZZ_COVERAGE})
