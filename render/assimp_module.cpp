#include "render/assimp_module.h"

#include "io/shared_library.h"

namespace occsim::render {

const AssimpModule& assimp_module() {
  static const AssimpModule module = [] {
    const io::SharedLibrary library(OCCSIM_ASSIMP_MODULE, false,
                                    "built with occsim: cmake --build build");
    AssimpModule m;
    m.read_mesh = library.function<AssimpModule::ReadMesh>("occsim_assimp_read_mesh");
    m.encode_glb = library.function<AssimpModule::EncodeGlb>("occsim_assimp_encode_glb");
    return m;
  }();
  return module;
}

}  // namespace occsim::render
