// A run as a glTF 2.0 binary (.glb) through assimp's exporter: one node and mesh per part, each
// with a material of its colour (metallic 0, so viewers shade it like the frames' Blinn-Phong
// plastic), and one animation with translation, rotation and scale tracks for the parts that
// move, keyed at every recorded state. glTF is Y-up; the file keeps occsim's SAE axes (x
// forward, y right, z down) under a root node turned by +90 degrees about x, so that viewers
// show the scene upright. assimp is the module render/assimp_module.h loads at the first call.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "render/mesh.h"

namespace occsim::render {

struct GltfMaterial {
  std::string name;
  Eigen::Vector3f colour;     // linear RGB 0..1 (glTF's base colour is linear too)
  bool double_sided = false;  // false: seen from the side its triangles face only
};

struct GltfPart {
  std::string name;  // the node's name, unique in the file
  Mesh mesh;         // in the part's frame
  unsigned material = 0;
  // The part frame in W: fixed (placement_W) when the key lists are empty, else per key.
  Eigen::Matrix4f placement_W = Eigen::Matrix4f::Identity();
  std::vector<Eigen::Vector3f> position_m;   // per key, W
  std::vector<Eigen::Quaternionf> rotation;  // per key, part frame to W
  std::vector<Eigen::Vector3f> scale;        // per key, along the part's axes; empty: 1
};

// Writes the parts animated over `times_s` to path (atomically, io::write_file); throws
// std::runtime_error with assimp's reason if it cannot encode, io::OutputError if it cannot write.
void export_glb(const std::string& path, const std::vector<GltfMaterial>& materials,
                const std::vector<GltfPart>& parts, const std::vector<double>& times_s);

}  // namespace occsim::render
