// A run as a glTF binary (.glb) through assimp's exporter: one node and mesh per segment (its
// Hanavan solid) and one animation with a translation and rotation track per segment, keyed at
// every recorded state. glTF is Y-up; the file keeps occsim's SAE axes (x forward, y right,
// z down) under a root node turned by +90 degrees about x, so that viewers show the body upright.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "render/mesh.h"

namespace occsim::render {

struct AnimatedPart {
  std::string name;
  Mesh mesh;                                 // in the part's frame
  std::vector<Eigen::Vector3d> position_m;   // per key, W
  std::vector<Eigen::Quaterniond> rotation;  // per key, part frame to W
};

// Writes the parts animated over `times_s` to path (atomically, io::write_file); throws
// std::runtime_error with assimp's reason if it cannot encode, io::OutputError if it cannot write.
void export_glb(const std::string& path, const std::vector<AnimatedPart>& parts,
                const std::vector<double>& times_s);

}  // namespace occsim::render
