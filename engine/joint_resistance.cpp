#include "engine/joint_resistance.h"

#include <cmath>

#include "engine/joint_angles.h"
#include "engine/so3.h"

namespace occsim::engine {
namespace {

// Returns S'(e): the stop torque magnitude at penetration e >= 0 past a limit.
double stop_torque_Nm(const JointResistance& r, double e) {
  const double ratio = e / r.stop_stiffening_rad;
  return r.stop_stiffness_Nm_per_rad * e * (1.0 + ratio * ratio);
}

}  // namespace

Eigen::Vector3d elastic_torque_anatomical_Nm(const JointResistance& r,
                                             const Eigen::Vector3d& angles_rad) {
  Eigen::Vector3d torque;
  for (int i = 0; i < 3; ++i) {
    const AxisResistance& ax = r.axes[i];
    const double a = angles_rad[i];
    double t = -ax.stiffness_Nm_per_rad * (a - ax.neutral_rad);
    if (a > ax.max_rad) t -= stop_torque_Nm(r, a - ax.max_rad);
    if (a < ax.min_rad) t += stop_torque_Nm(r, ax.min_rad - a);
    torque[i] = t;
  }
  return torque;
}

Eigen::Vector3d resistance_torque_child_Nm(body::Joint j, const JointResistance& r,
                                           const Eigen::Vector3d& phi_rad,
                                           const Eigen::Vector3d& omega_rel_child_rad_s) {
  const Eigen::Matrix3d P = anatomical_from_rotation_vector(j);
  // Power balance: tau . omega = tau . J_r dphi/dt = -dV/dphi . dphi/dt gives tau = -J_r^-T dV.
  const Eigen::Vector3d generalized = P.transpose() * elastic_torque_anatomical_Nm(r, P * phi_rad);
  Eigen::Vector3d torque = right_jacobian_inverse(phi_rad).transpose() * generalized;
  torque -= r.damping_Nms_per_rad * omega_rel_child_rad_s;
  if (r.friction_Nm > 0) {
    const double speed = omega_rel_child_rad_s.norm();
    const double ws = r.friction_speed_rad_per_s;
    torque -= r.friction_Nm * omega_rel_child_rad_s / std::sqrt(speed * speed + ws * ws);
  }
  return torque;
}

double effective_damping_Nms_per_rad(const JointResistance& r) {
  return r.damping_Nms_per_rad + r.friction_Nm / r.friction_speed_rad_per_s;
}

}  // namespace occsim::engine
