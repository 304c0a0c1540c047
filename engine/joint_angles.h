// Anatomical joint angles: flexion, abduction and twist of a spherical joint.
//
// A joint's relative rotation R_PC (child segment frame to parent segment frame) is written as
// R_PC = R_zero * R, R_zero the joint's anatomical zero (the standing reference posture with the
// foot at right angles to the shank), and R = exp(s^) Rz(t) split into swing and twist (as
// ragdoll and biomechanics joint limits are, e.g. Jolt's swing-twist constraint): the swing
// s = (s_x, s_y, 0), a rotation vector perpendicular to the child's long axis z, takes that axis
// from its zero direction to where it points along the great circle; the twist t turns the
// child about its own axis. The joint coordinates q = (s_x, s_y, t) (child frame of the zero
// pose) are unique for swings below 180 degrees and do not mix: a flexed head that turns keeps
// its flexion and gains twist, not abduction. Their rates are omega = M(q) dq/dt with
// M = [Rz(t)^T J_r(s) e_x, Rz(t)^T J_r(s) e_y, e_z] (omega the child's angular velocity relative
// to the parent, child frame). The anatomical angles are q's components with anatomical names
// and signs:
//   flexion   about the lateral axis y: flexion positive (hip and shoulder forward, knee
//             bending the heel back, elbow bringing the hand forward, ankle dorsiflexion,
//             lumbar and neck bending forward);
//   abduction about the forward axis x (for the ankle: about the foot's vertical axis): away
//             from the midline positive (for lumbar and neck: bending to the right);
//   twist     about the child's long axis: external rotation positive (ankle: inversion; lumbar
//             and neck: turning to the right).
// Left joints mirror right ones, so equal angles give mirror-image postures. docs/conventions.md
// has the table.
#pragma once

#include <Eigen/Core>

#include "body/segment.h"

namespace occsim::engine {

inline constexpr int kFlexion = 0;
inline constexpr int kAbduction = 1;
inline constexpr int kTwist = 2;

// Returns the names of the three anatomical axes, in index order.
const char* anatomical_axis_name(int axis);

// Returns R_zero, the child-to-parent rotation of the joint's anatomical zero.
Eigen::Matrix3d zero_rotation(body::Joint j);

// Returns the signed permutation P with anatomical angles a = P * q (q the joint coordinates).
Eigen::Matrix3d anatomical_from_joint_coordinates(body::Joint j);

// Joint coordinates with the cosines and sines of the swing's angle |s| and of the twist t, from
// which the velocity map is made without trigonometry of its own.
struct JointCoordinates {
  Eigen::Vector3d q_rad = Eigen::Vector3d::Zero();
  double cos_swing = 1, sin_swing = 0;
  double cos_twist = 1, sin_twist = 0;
};

// Returns the joint coordinates q = (s_x, s_y, t) (rad) of a rotation R from the zero pose.
Eigen::Vector3d joint_coordinates_rad(const Eigen::Matrix3d& R);
// Returns the same with their cosines and sines.
JointCoordinates joint_coordinates(const Eigen::Matrix3d& R);
// Returns the coordinates q (rad) with their cosines and sines.
JointCoordinates joint_coordinates_at(const Eigen::Vector3d& q_rad);

// Returns the rotation from the zero pose with joint coordinates q (rad).
Eigen::Matrix3d rotation_from_joint_coordinates(const Eigen::Vector3d& q_rad);

// Returns M(q): the relative angular velocity (child frame) is M dq/dt.
Eigen::Matrix3d joint_velocity_map(const Eigen::Vector3d& q_rad);
Eigen::Matrix3d joint_velocity_map(const JointCoordinates& c);

// Returns the anatomical angles (rad) of a child-to-parent rotation.
Eigen::Vector3d anatomical_angles_rad(body::Joint j, const Eigen::Matrix3d& R_PC);

// Returns the child-to-parent rotation with these anatomical angles (rad).
Eigen::Matrix3d relative_rotation(body::Joint j, const Eigen::Vector3d& angles_rad);

}  // namespace occsim::engine
