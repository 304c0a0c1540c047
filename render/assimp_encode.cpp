// The assimp module's glTF encoding (render/assimp_module.h): the parts as an aiScene, then
// assimp's glb2 exporter, in memory.
#include <assimp/material.h>
#include <assimp/scene.h>

#include <assimp/Exporter.hpp>

#include "render/assimp_module.h"

namespace {

using occsim::render::GltfMaterial;
using occsim::render::GltfPart;
using occsim::render::Mesh;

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

aiMaterial* to_ai(const GltfMaterial& m) {
  auto* a = new aiMaterial;
  const aiString name(m.name);
  a->AddProperty(&name, AI_MATKEY_NAME);
  const aiColor4D colour(m.colour.x(), m.colour.y(), m.colour.z(), 1.0f);
  a->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
  a->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
  const float metallic = 0.0f, roughness = 0.6f;
  a->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
  a->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
  const int two_sided = m.double_sided ? 1 : 0;
  a->AddProperty(&two_sided, 1, AI_MATKEY_TWOSIDED);
  return a;
}

aiMatrix4x4 to_ai(const Eigen::Matrix4f& m) {
  return aiMatrix4x4(m(0, 0), m(0, 1), m(0, 2), m(0, 3), m(1, 0), m(1, 1), m(1, 2), m(1, 3),
                     m(2, 0), m(2, 1), m(2, 2), m(2, 3), m(3, 0), m(3, 1), m(3, 2), m(3, 3));
}

aiNodeAnim* animation_of(const GltfPart& p, const std::vector<double>& times_s) {
  auto* channel = new aiNodeAnim;
  channel->mNodeName = p.name;
  const unsigned keys = static_cast<unsigned>(times_s.size());
  channel->mNumPositionKeys = keys;
  channel->mPositionKeys = new aiVectorKey[keys];
  channel->mNumRotationKeys = keys;
  channel->mRotationKeys = new aiQuatKey[keys];
  if (!p.scale.empty()) {
    channel->mNumScalingKeys = keys;
    channel->mScalingKeys = new aiVectorKey[keys];
  }
  for (unsigned k = 0; k < keys; ++k) {
    const Eigen::Vector3f& x = p.position_m[k];
    const Eigen::Quaternionf& q = p.rotation[k];
    channel->mPositionKeys[k] = aiVectorKey(times_s[k], aiVector3D(x.x(), x.y(), x.z()));
    channel->mRotationKeys[k] = aiQuatKey(times_s[k], aiQuaternion(q.w(), q.x(), q.y(), q.z()));
    if (!p.scale.empty()) {
      const Eigen::Vector3f& s = p.scale[k];
      channel->mScalingKeys[k] = aiVectorKey(times_s[k], aiVector3D(s.x(), s.y(), s.z()));
    }
  }
  return channel;
}

}  // namespace

bool occsim_assimp_encode_glb(const std::vector<GltfMaterial>& materials,
                              const std::vector<GltfPart>& parts,
                              const std::vector<double>& times_s, std::string& glb,
                              std::string& error) {
  // Everything is allocated with new: the aiScene frees it.
  auto* scene = new aiScene;
  scene->mNumMaterials = static_cast<unsigned>(materials.size());
  scene->mMaterials = new aiMaterial*[materials.size()];
  for (std::size_t i = 0; i < materials.size(); ++i) scene->mMaterials[i] = to_ai(materials[i]);
  const unsigned n = static_cast<unsigned>(parts.size());
  scene->mNumMeshes = n;
  scene->mMeshes = new aiMesh*[n];
  scene->mRootNode = new aiNode("occsim_run");
  // SAE (z down) to glTF (y up): a turn of +90 degrees about x maps (x, y, z) to (x, -z, y).
  scene->mRootNode->mTransformation = aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
  scene->mRootNode->mNumChildren = n;
  scene->mRootNode->mChildren = new aiNode*[n];
  std::vector<aiNodeAnim*> channels;
  for (unsigned i = 0; i < n; ++i) {
    const GltfPart& p = parts[i];
    scene->mMeshes[i] = to_ai(p.mesh, p.material);
    auto* node = new aiNode(p.name);
    node->mParent = scene->mRootNode;
    node->mTransformation = to_ai(p.placement_W);
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{i};
    scene->mRootNode->mChildren[i] = node;
    if (!p.position_m.empty()) channels.push_back(animation_of(p, times_s));
  }
  if (!channels.empty()) {
    auto* animation = new aiAnimation;
    animation->mName = "run";
    animation->mTicksPerSecond = 1.0;  // keys in seconds
    animation->mDuration = times_s.empty() ? 0 : times_s.back();
    animation->mNumChannels = static_cast<unsigned>(channels.size());
    animation->mChannels = new aiNodeAnim*[channels.size()];
    std::copy(channels.begin(), channels.end(), animation->mChannels);
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation* [1] { animation };
  }
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene, "glb2");
  delete scene;
  if (blob == nullptr) {
    error = exporter.GetErrorString();
    return false;
  }
  glb.assign(static_cast<const char*>(blob->data), blob->size);
  return true;
}
