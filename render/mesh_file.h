// Meshes read from asset files through assimp (OBJ, glTF/GLB, STL, PLY and the rest assimp 5.2
// imports), triangulated, with smooth normals, every node's transform applied; assimp is the
// module render/assimp_module.h loads at the first call.
#pragma once

#include <string>

#include "render/mesh.h"

namespace occsim::render {

// Returns all meshes of the file merged into one, in the file's own frame and units. Throws
// std::runtime_error with assimp's reason if the file cannot be read.
Mesh load_mesh_file(const std::string& path);

}  // namespace occsim::render
