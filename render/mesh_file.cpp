#include "render/mesh_file.h"

#include <stdexcept>

#include "render/assimp_module.h"

namespace occsim::render {

Mesh load_mesh_file(const std::string& path) {
  Mesh m;
  std::string error;
  if (!assimp_module().read_mesh(path, m, error)) throw std::runtime_error(error);
  return m;
}

}  // namespace occsim::render
