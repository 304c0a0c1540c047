# render/: off-screen OpenGL (OSMesa) frames of recorded runs, PNG writing, captions. Downstream
# of engine/: it draws meshes and poses it is given and never steps a simulation.
add_library(occsim_render
  assimp_module.cpp
  caption.cpp
  fxaa.cpp
  gl_api.cpp
  gl_context.cpp
  gltf_export.cpp
  mesh.cpp
  mesh_file.cpp
  png_writer.cpp
  renderer.cpp
)
target_include_directories(occsim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_render PUBLIC occsim_body occsim_io Eigen3::Eigen
                      PRIVATE PkgConfig::STB PNG::PNG Threads::Threads occsim_warnings)
# assimp's part, a module loaded only by the runs that read mesh files or export glTF
# (render/assimp_module.h). It takes assimp's headers and library; the program, neither.
add_library(occsim_assimp MODULE assimp_read.cpp assimp_encode.cpp)
target_include_directories(occsim_assimp PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_assimp PRIVATE assimp::assimp Eigen3::Eigen occsim_warnings)
add_dependencies(occsim_render occsim_assimp)
set_source_files_properties(assimp_module.cpp PROPERTIES COMPILE_DEFINITIONS
                            OCCSIM_ASSIMP_MODULE="$<TARGET_FILE:occsim_assimp>")
# OSMesa's headers only: the library is loaded at run time, when a frame is drawn (gl_api.h).
target_include_directories(occsim_render PRIVATE ${OSMESA_INCLUDE_DIRS})
