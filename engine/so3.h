// Rotation-vector calculus on SO(3): exponential, logarithm and the right Jacobian.
//
// A rotation R = exp(phi^) with rotation vector phi (axis times angle, |phi| <= pi). The body
// angular velocity of R(t) (in the rotated frame) is omega = J_r(phi) * dphi/dt.
#pragma once

#include <Eigen/Core>

namespace occsim::engine {

// Returns the rotation matrix exp(phi^) of a rotation vector phi (rad).
Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d& phi_rad);

// Returns the rotation vector (rad, |phi| <= pi) of a rotation matrix.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R);

// Returns the right Jacobian J_r(phi): body angular velocity = J_r * dphi/dt.
Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& phi_rad);
// Returns the same from the cosine and sine of |phi|, when the caller has them.
Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& phi_rad, double cos_theta, double sin_theta);

// Returns the skew-symmetric matrix v^ with v^ w = v x w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

}  // namespace occsim::engine
