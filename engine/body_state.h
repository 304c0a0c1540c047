// The mutable state of an articulated body at one instant (like MuJoCo's mjData): pose and
// velocity of every link and the relative motion at every joint, in the world frame W.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace occsim::engine {

struct LinkState {
  Eigen::Matrix3d R_WS;        // segment frame to world
  Eigen::Vector3d p_WScm_m;    // centre of mass in W
  Eigen::Vector3d v_WScm_mps;  // centre-of-mass velocity in W
  Eigen::Vector3d w_WS_rad_s;  // angular velocity in W
};

struct JointState {
  Eigen::Matrix3d R_PC;                 // child frame to parent frame
  Eigen::Vector3d q_rad;                // joint coordinates from the joint's zero (joint_angles.h)
  Eigen::Vector3d w_PC_in_child_rad_s;  // child's angular velocity relative to the parent
  // M(q)^-1 (joint_angles.h): the coordinates' rates dq/dt = q_rate_from_w * w_PC_in_child
  // (rad/s); the identity at q = 0.
  Eigen::Matrix3d q_rate_from_w = Eigen::Matrix3d::Identity();
  // A sliding joint's slide (articulation.h): how far its centre has moved in the parent frame
  // from its place, along the parent's x, y and z axes (m; 0 along an axis it does not slide),
  // and its rate (m/s).
  Eigen::Vector3d slide_P_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d slide_rate_P_mps = Eigen::Vector3d::Zero();
};

struct BodyState {
  double time_s = 0;
  std::vector<LinkState> links;    // indexed like Articulation::links
  std::vector<JointState> joints;  // indexed like links; entry 0 (the base) is unused
};

// External loads and joint torques to apply during the next step.
struct Loads {
  std::vector<Eigen::Vector3d> force_W_N;          // at each link's centre of mass
  std::vector<Eigen::Vector3d> torque_W_Nm;        // on each link
  std::vector<Eigen::Vector3d> joint_torque_C_Nm;  // on the child by its parent, child frame
  // Along a sliding joint's slide axes, on the child by its parent (N, parent frame; the parent
  // takes the opposite); the components along axes the joint does not slide are ignored.
  std::vector<Eigen::Vector3d> joint_slide_force_P_N;

  // Returns zero loads for n links.
  static Loads zero(std::size_t n) {
    return {std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()),
            std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()),
            std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero()),
            std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero())};
  }
  // Sets every load to zero, keeping the sizes.
  void clear() {
    for (auto* v : {&force_W_N, &torque_W_Nm, &joint_torque_C_Nm, &joint_slide_force_P_N})
      for (Eigen::Vector3d& x : *v) x.setZero();
  }
};

}  // namespace occsim::engine
