#include "render/gltf_export.h"

#include <stdexcept>

#include "io/output_file.h"
#include "render/assimp_module.h"

namespace occsim::render {

void export_glb(const std::string& path, const std::vector<GltfMaterial>& materials,
                const std::vector<GltfPart>& parts, const std::vector<double>& times_s) {
  // Encoded in memory, then written by io::write_file: a failure to write reports the path and
  // the OS's reason, and no partial file stays.
  std::string glb, error;
  if (!assimp_module().encode_glb(materials, parts, times_s, glb, error))
    throw std::runtime_error("glTF export failed: " + error);
  io::write_file(path, glb);
}

}  // namespace occsim::render
