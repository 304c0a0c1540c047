# render/: off-screen OpenGL (OSMesa) frames of recorded runs, PNG writing, captions. Downstream
# of engine/: it draws meshes and poses it is given and never steps a simulation.
add_library(occsim_render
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
                      PRIVATE PkgConfig::STB PNG::PNG Threads::Threads assimp::assimp
                      occsim_warnings)
# OSMesa's headers only: the library is loaded at run time, when a frame is drawn (gl_api.h).
target_include_directories(occsim_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(occsim_render PRIVATE ${CMAKE_DL_LIBS})
