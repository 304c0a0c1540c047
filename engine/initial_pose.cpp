#include "engine/initial_pose.h"

#include "engine/joint_angles.h"

namespace occsim::engine {
namespace {

// Sets link k's pose in W from its parent's (already set) and its joint rotation R_PC, at rest.
void pose_link(const Articulation& a, std::size_t k, const Eigen::Matrix3d& R_PC, BodyState& s) {
  const Link& link = a.links[k];
  const LinkState& parent = s.links[link.parent];
  LinkState& l = s.links[k];
  l.R_WS = parent.R_WS * R_PC;
  l.p_WScm_m =
      parent.p_WScm_m + parent.R_WS * link.pivot_in_parent_m - l.R_WS * link.pivot_in_child_m;
  s.joints[k].R_PC = R_PC;
}

}  // namespace

InitialPose initial_pose_from_angles(const Articulation& a,
                                     const std::array<Eigen::Vector3d, body::kJointCount>& angles,
                                     const Eigen::Matrix3d& R_W_base,
                                     const Eigen::Vector3d& p_W_base_m) {
  InitialPose initial;
  initial.R_W_base = R_W_base;
  initial.p_W_base_m = p_W_base_m;
  initial.R_PC.assign(a.links.size(), Eigen::Matrix3d::Identity());
  for (std::size_t k = 1; k < a.links.size(); ++k) {
    const body::Joint j = *a.links[k].joint;
    initial.R_PC[k] = relative_rotation(j, angles[body::index_of(j)]);
  }
  return initial;
}

BodyState posed_state(const Articulation& a, const InitialPose& pose) {
  BodyState s;
  s.links.resize(a.links.size());
  s.joints.resize(a.links.size());
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    LinkState& l = s.links[k];
    l.v_WScm_mps.setZero();
    l.w_WS_rad_s.setZero();
    if (k == 0) {
      l.R_WS = pose.R_W_base;
      l.p_WScm_m = pose.p_W_base_m;
      continue;
    }
    pose_link(a, k, pose.R_PC[k], s);
    s.joints[k].q_rad.setZero();
    s.joints[k].w_PC_in_child_rad_s.setZero();
  }
  return s;
}

void repose_links(const Articulation& a,
                  const std::array<Eigen::Vector3d, body::kJointCount>& angles,
                  std::initializer_list<int> links, BodyState& s) {
  for (const int k : links) {
    const body::Joint j = *a.links[k].joint;
    pose_link(a, k, relative_rotation(j, angles[body::index_of(j)]), s);
  }
}

}  // namespace occsim::engine
