// Anatomical joint angles: flexion, abduction and twist of a spherical joint.
//
// A joint's relative rotation R_PC (child segment frame to parent segment frame) is written as
// R_PC = R_zero * exp(phi^), where R_zero is the joint's anatomical zero (the standing
// reference posture with the foot at right angles to the shank) and phi the rotation vector
// from it. The anatomical angles are phi's components with anatomical names and signs:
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

// Returns the signed permutation P with anatomical angles a = P * phi (phi in the child frame
// of the zero pose).
Eigen::Matrix3d anatomical_from_rotation_vector(body::Joint j);

// Returns the anatomical angles (rad) of a child-to-parent rotation.
Eigen::Vector3d anatomical_angles_rad(body::Joint j, const Eigen::Matrix3d& R_PC);

// Returns the child-to-parent rotation with these anatomical angles (rad).
Eigen::Matrix3d relative_rotation(body::Joint j, const Eigen::Vector3d& angles_rad);

}  // namespace occsim::engine
