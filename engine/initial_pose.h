// Where a body starts: the base's pose in W and every joint's rotation, at rest; and the link
// poses that follow from them by forward kinematics (without Bullet):
//   R_WC = R_WP R_PC,   p_C = p_P + R_WP pivot_in_parent - R_WC pivot_in_child,
// which is how engine::World sets up its btMultiBody.
#pragma once

#include <Eigen/Core>
#include <array>
#include <initializer_list>
#include <vector>

#include "body/segment.h"
#include "engine/articulation.h"
#include "engine/body_state.h"

namespace occsim::engine {

struct InitialPose {
  Eigen::Matrix3d R_W_base = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_W_base_m = Eigen::Vector3d::Zero();  // base centre of mass
  std::vector<Eigen::Matrix3d> R_PC;  // per link (entry 0 unused): child to parent rotation
};

// Returns the initial pose with the joints at these anatomical angles (rad, per body::Joint) and
// the base centre of mass at p_W_base_m with orientation R_W_base.
InitialPose initial_pose_from_angles(const Articulation& a,
                                     const std::array<Eigen::Vector3d, body::kJointCount>& angles,
                                     const Eigen::Matrix3d& R_W_base,
                                     const Eigen::Vector3d& p_W_base_m);

// Returns the state of the articulation at rest in the pose: link poses in W, zero velocities
// (joint coordinates are left at zero: placement needs only where the links are).
BodyState posed_state(const Articulation& a, const InitialPose& pose);

// Re-poses, in the given order (parents before children), the listed links of a state made by
// posed_state for these joint angles (rad), leaving every other link as it was: the cheap update
// when only the joints above those links changed.
void repose_links(const Articulation& a,
                  const std::array<Eigen::Vector3d, body::kJointCount>& angles,
                  std::initializer_list<int> links, BodyState& s);

}  // namespace occsim::engine
