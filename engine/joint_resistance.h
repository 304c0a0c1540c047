// Passive joint resistance: elastic torque about a neutral pose, range-of-motion stops that
// stiffen steeply past the anatomical limits, viscous damping and smoothed Coulomb friction.
//
// With anatomical angles a (rad, see joint_angles.h) and per-axis limits [min, max], the
// potential is V(a) = sum_i ( k_i (a_i - n_i)^2 / 2 + S(e_i) ), where e_i is how far a_i lies
// outside [min_i, max_i] and S'(e) = k_stop e (1 + (e / e_ref)^2): zero at the limit, stiffening
// with penetration. The torque on the child, in its frame, is -J_r^-T P^T dV/da (exactly
// conservative), plus -c w - f w / sqrt(|w|^2 + w_s^2) with w the child's angular velocity
// relative to the parent in the child frame.
#pragma once

#include <Eigen/Core>
#include <array>

#include "body/segment.h"

namespace occsim::engine {

struct AxisResistance {
  double min_rad = 0;               // range-of-motion limit (anatomical angle)
  double max_rad = 0;               // range-of-motion limit (anatomical angle)
  double neutral_rad = 0;           // angle of zero elastic torque
  double stiffness_Nm_per_rad = 0;  // elastic stiffness about the neutral angle
};

struct JointResistance {
  std::array<AxisResistance, 3> axes;  // flexion, abduction, twist
  double damping_Nms_per_rad = 0;      // viscous, on the relative angular velocity
  double friction_Nm = 0;              // Coulomb-like, smoothed below friction_speed_rad_per_s
  double friction_speed_rad_per_s = 0.05;
  double stop_stiffness_Nm_per_rad = 0;  // stiffness at the range-of-motion limit
  double stop_stiffening_rad = 0.0873;   // e_ref: the stop torque doubles its slope at e = e_ref
};

// Returns the generalized elastic and stop torques (N m) on the anatomical angles: -dV/da.
Eigen::Vector3d elastic_torque_anatomical_Nm(const JointResistance& r,
                                             const Eigen::Vector3d& angles_rad);

// Returns the resistance torque on the child segment, in the child frame (N m), for rotation
// vector phi from the joint's zero and relative angular velocity omega (child frame, rad/s).
Eigen::Vector3d resistance_torque_child_Nm(body::Joint j, const JointResistance& r,
                                           const Eigen::Vector3d& phi_rad,
                                           const Eigen::Vector3d& omega_rel_child_rad_s);

// Returns the largest viscous coefficient (N m s/rad) the joint presents to the integrator:
// damping plus friction over its smoothing speed.
double effective_damping_Nms_per_rad(const JointResistance& r);

}  // namespace occsim::engine
