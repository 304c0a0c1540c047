#include "render/gltf_export.h"

#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "io/output_file.h"

namespace occsim::render {
namespace {

aiMesh* to_ai(const Mesh& m, unsigned material) {
  auto* a = new aiMesh;
  a->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  a->mMaterialIndex = material;
  a->mNumVertices = static_cast<unsigned>(m.positions.size());
  a->mVertices = new aiVector3D[a->mNumVertices];
  a->mNormals = new aiVector3D[a->mNumVertices];
  for (unsigned i = 0; i < a->mNumVertices; ++i) {
    a->mVertices[i] = aiVector3D(m.positions[i].x(), m.positions[i].y(), m.positions[i].z());
    a->mNormals[i] = aiVector3D(m.normals[i].x(), m.normals[i].y(), m.normals[i].z());
  }
  a->mNumFaces = static_cast<unsigned>(m.indices.size() / 3);
  a->mFaces = new aiFace[a->mNumFaces];
  for (unsigned f = 0; f < a->mNumFaces; ++f) {
    a->mFaces[f].mNumIndices = 3;
    a->mFaces[f].mIndices =
        new unsigned[3]{m.indices[3 * f], m.indices[3 * f + 1], m.indices[3 * f + 2]};
  }
  return a;
}

}  // namespace

void export_glb(const std::string& path, const std::vector<AnimatedPart>& parts,
                const std::vector<double>& times_s) {
  // Everything is allocated with new: the aiScene frees it.
  auto* scene = new aiScene;
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial };
  const unsigned n = static_cast<unsigned>(parts.size());
  scene->mNumMeshes = n;
  scene->mMeshes = new aiMesh*[n];
  scene->mRootNode = new aiNode("occsim_run");
  // SAE (z down) to glTF (y up): a turn of +90 degrees about x maps (x, y, z) to (x, -z, y).
  scene->mRootNode->mTransformation = aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
  scene->mRootNode->mNumChildren = n;
  scene->mRootNode->mChildren = new aiNode*[n];
  auto* animation = new aiAnimation;
  animation->mName = "run";
  animation->mTicksPerSecond = 1.0;  // keys in seconds
  animation->mDuration = times_s.empty() ? 0 : times_s.back();
  animation->mNumChannels = n;
  animation->mChannels = new aiNodeAnim*[n];
  for (unsigned i = 0; i < n; ++i) {
    const AnimatedPart& p = parts[i];
    scene->mMeshes[i] = to_ai(p.mesh, 0);
    auto* node = new aiNode(p.name);
    node->mParent = scene->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{i};
    scene->mRootNode->mChildren[i] = node;
    auto* channel = new aiNodeAnim;
    channel->mNodeName = p.name;
    const unsigned keys = static_cast<unsigned>(times_s.size());
    channel->mNumPositionKeys = keys;
    channel->mPositionKeys = new aiVectorKey[keys];
    channel->mNumRotationKeys = keys;
    channel->mRotationKeys = new aiQuatKey[keys];
    for (unsigned k = 0; k < keys; ++k) {
      const Eigen::Vector3d& x = p.position_m[k];
      const Eigen::Quaterniond& q = p.rotation[k];
      channel->mPositionKeys[k] =
          aiVectorKey(times_s[k], aiVector3D(static_cast<float>(x.x()), static_cast<float>(x.y()),
                                             static_cast<float>(x.z())));
      channel->mRotationKeys[k] =
          aiQuatKey(times_s[k], aiQuaternion(static_cast<float>(q.w()), static_cast<float>(q.x()),
                                             static_cast<float>(q.y()), static_cast<float>(q.z())));
    }
    animation->mChannels[i] = channel;
  }
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation* [1] { animation };
  // Encoded in memory, then written by io::write_file: a failure to write reports the path and
  // the OS's reason, and no partial file stays.
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene, "glb2");
  delete scene;
  if (blob == nullptr)
    throw std::runtime_error(std::string("glTF export failed: ") + exporter.GetErrorString());
  io::write_file(path, std::string_view(static_cast<const char*>(blob->data), blob->size));
}

}  // namespace occsim::render
