# render/: off-screen OpenGL (OSMesa) frames of recorded runs, PNG writing, captions. Downstream
# of engine/: it draws meshes and poses it is given and never steps a simulation.
add_library(occsim_render
  caption.cpp
  gl_context.cpp
  gltf_export.cpp
  mesh.cpp
  mesh_file.cpp
  png_writer.cpp
  renderer.cpp
)
target_include_directories(occsim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(occsim_render PUBLIC occsim_body occsim_io Eigen3::Eigen
                      PRIVATE PkgConfig::OSMESA PkgConfig::STB PNG::PNG Threads::Threads assimp::assimp
                      occsim_warnings)
