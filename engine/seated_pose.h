// The seated pose of an occupant at one instant, as a seating engineer checks it: the H-point
// (here the midpoint of the hip joint centres, which SAE J826's H-point approximates), knees
// (knee joint centres), heels and toes (the lowest points of the foot's rear and front rims), and
// for every interior surface the segment nearest to its front face and the gap between them.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/body_state.h"
#include "engine/contact.h"

namespace occsim::engine {

struct SurfaceClearance {
  std::string surface;
  body::Segment nearest{};  // the segment closest to the surface's front face
  double clearance_m = 0;   // its gap to the face (negative: pressed in)
};

struct SeatedPose {
  Eigen::Vector3d h_point_W_m;              // midpoint of the hip joint centres, W
  std::array<Eigen::Vector3d, 2> knee_W_m;  // right, left knee joint centres, W
  std::array<Eigen::Vector3d, 2> heel_W_m;  // lowest point (along W's z) of each foot's rear rim
  std::array<Eigen::Vector3d, 2> toe_W_m;   // lowest point of each foot's front rim
  // Per vehicle surface: the segment nearest to its front face among those in front of it, over
  // the face by any of their cross-sections (the rectangle widened by 20 mm, so that an edge's
  // near miss is reported too); surfaces with no segment over them are left out.
  std::vector<SurfaceClearance> clearances;
};

// Returns the seated pose of the state.
SeatedPose seated_pose(const body::BodyModel& model, const Articulation& a, const BodyState& s,
                       const std::vector<ContactSurface>& surfaces);

}  // namespace occsim::engine
