// Where seating (scenes/seating.h) put the occupant before settling: every joint's initial
// anatomical angles and the base's position. A settled state keeps it, so that a run starting
// from one (the settle cache, occupant.initial_state) assembles the same body, neutral angles
// included, without searching for the seated pose again.
#pragma once

#include <Eigen/Core>
#include <array>

#include "body/segment.h"

namespace occsim::scenes {

struct SeatedStart {
  std::array<Eigen::Vector3d, body::kJointCount> joint_angles_rad;  // per joint (body::Joint)
  Eigen::Vector3d p_W_base_m = Eigen::Vector3d::Zero();             // base centre of mass, W
};

}  // namespace occsim::scenes
