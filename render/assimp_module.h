// What occsim does through assimp, built apart as a module (liboccsim_assimp.so, a shared library
// loaded at run time: io/shared_library.h) so that only the runs that read mesh files or export
// glTF load assimp; linked into the program, its 44,000 relocations cost every occsim process
// 4 ms at start. render/mesh_file.h and render/gltf_export.h call it; the module defines the
// entry points below (render/assimp_read.cpp, render/assimp_encode.cpp).
#pragma once

#include <string>
#include <vector>

#include "render/gltf_export.h"
#include "render/mesh.h"

namespace occsim::render {

struct AssimpModule {
  // Reads every mesh of the file at `path` into `mesh` (merged, in the file's frame and units);
  // returns false with assimp's reason in `error`.
  using ReadMesh = bool(const std::string& path, Mesh& mesh, std::string& error);
  // Encodes the parts animated over times_s as glTF 2.0 binary into `glb`; returns false with
  // assimp's reason in `error`.
  using EncodeGlb = bool(const std::vector<GltfMaterial>& materials,
                         const std::vector<GltfPart>& parts, const std::vector<double>& times_s,
                         std::string& glb, std::string& error);
  ReadMesh* read_mesh = nullptr;
  EncodeGlb* encode_glb = nullptr;
};

// Returns the module's entry points, loading it the first time (thread-safe); throws
// std::runtime_error naming the module if it cannot be loaded.
const AssimpModule& assimp_module();

}  // namespace occsim::render

// The module's entry points (C names, for dlsym).
extern "C" occsim::render::AssimpModule::ReadMesh occsim_assimp_read_mesh;
extern "C" occsim::render::AssimpModule::EncodeGlb occsim_assimp_encode_glb;
