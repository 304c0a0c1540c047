// The assimp module's reading of mesh files (render/assimp_module.h): triangulated, with smooth
// normals, every node's transform applied.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "render/assimp_module.h"

bool occsim_assimp_read_mesh(const std::string& path, occsim::render::Mesh& m, std::string& error) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                  aiProcess_PreTransformVertices | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mNumMeshes == 0) {
    error = scene == nullptr ? importer.GetErrorString() : "the file holds no mesh";
    return false;
  }
  m = {};
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* part = scene->mMeshes[i];
    const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      m.positions.emplace_back(p.x, p.y, p.z);
      const aiVector3D n = part->HasNormals() ? part->mNormals[v] : aiVector3D(0, 0, 1);
      m.normals.emplace_back(n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      for (unsigned k = 0; k < 3; ++k) m.indices.push_back(base + face.mIndices[k]);
    }
  }
  return true;
}
