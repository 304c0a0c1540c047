#include "engine/joint_resistance.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "engine/joint_angles.h"
#include "engine/joint_axis_inertia.h"

namespace occsim::engine {
namespace {

// Returns the penetration (rad) at which the exponential reaches M_max.
double linear_from_rad(const StopEnd& end, double max_moment_Nm) {
  return end.growth_rad * std::log1p(max_moment_Nm / end.moment_Nm);
}

}  // namespace

double stop_moment_Nm(const StopEnd& end, double max_moment_Nm, double e_rad) {
  if (end.moment_Nm <= 0) return 0;
  const double e_max = linear_from_rad(end, max_moment_Nm);
  if (e_rad <= e_max) return end.moment_Nm * std::expm1(e_rad / end.growth_rad);
  return max_moment_Nm + stop_stiffness_Nm_per_rad(end, max_moment_Nm, e_max) * (e_rad - e_max);
}

double stop_stiffness_Nm_per_rad(const StopEnd& end, double max_moment_Nm, double e_rad) {
  if (end.moment_Nm <= 0) return 0;
  const double e = std::min(e_rad, linear_from_rad(end, max_moment_Nm));
  return end.moment_Nm / end.growth_rad * std::exp(e / end.growth_rad);
}

double stop_damping_Nms_per_rad(const StopEnd& end, double max_moment_Nm, double damping_time_s,
                                double e_rad) {
  return damping_time_s * (stop_stiffness_Nm_per_rad(end, max_moment_Nm, e_rad) -
                           stop_stiffness_Nm_per_rad(end, max_moment_Nm, 0));
}

RangeLimit range_limit(const AxisResistance& axis, int end, const Eigen::Vector3d& a_rad) {
  const double fixed = end == 0 ? axis.min_rad : axis.max_rad;
  const LimitShift& s = axis.shift[end];
  if (s.axis < 0) return {fixed, 0};
  const double t = (a_rad[s.axis] - s.from_rad) / (s.to_rad - s.from_rad);
  if (t <= 0) return {fixed, 0};
  if (t >= 1) return {fixed + s.shift_rad, 0};
  return {fixed + t * s.shift_rad, s.slope()};
}

Eigen::Vector3d anatomical_moment_Nm(const JointResistance& r, const Eigen::Vector3d& a_rad,
                                     const Eigen::Vector3d& a_dot_rad_s) {
  Eigen::Vector3d moment;
  for (int i = 0; i < 3; ++i)
    moment[i] = -r.axes[i].stiffness_Nm_per_rad * (a_rad[i] - r.axes[i].neutral_rad);
  for (int i = 0; i < 3; ++i) {
    const AxisResistance& ax = r.axes[i];
    const double a = a_rad[i];
    // Past a limit the stop pushes back toward the range: e and its rate measured into the stop.
    auto stop = [&](const StopEnd& end, double e, double e_dot) {
      const double elastic = stop_moment_Nm(end, r.stop_max_moment_Nm, e);
      const double damping_Nms_per_rad =
          std::min(stop_damping_Nms_per_rad(end, r.stop_max_moment_Nm, r.stop_damping_time_s, e),
                   ax.stop_damping_cap_Nms_per_rad);
      const double viscous = damping_Nms_per_rad * e_dot;
      return std::max(0.0, elastic + viscous);
    };
    // Into the stop is up from the min (sign +1) and down from the max (-1). A limit that moves
    // with axis j: e's rate and the stop's moment on a_j take its slope in.
    for (int end = 0; end < 2; ++end) {
      const double into = end == 0 ? 1 : -1;
      const RangeLimit l = range_limit(ax, end, a_rad);
      const int j = ax.shift[end].axis;
      const double limit_rate = j < 0 ? 0 : l.slope * a_dot_rad_s[j];
      const double e = into * (l.limit_rad - a);
      if (e <= 0) continue;
      const double F = stop(ax.stop[end], e, into * (limit_rate - a_dot_rad_s[i]));
      moment[i] += into * F;
      if (j >= 0) moment[j] -= into * F * l.slope;
    }
  }
  return moment;
}

Eigen::Vector3d resistance_torque_child_Nm(body::Joint j, const JointResistance& r,
                                           const Eigen::Vector3d& q_rad,
                                           const Eigen::Matrix3d& q_rate_from_w,
                                           const Eigen::Vector3d& omega_rel_child_rad_s) {
  const Eigen::Matrix3d P = anatomical_from_joint_coordinates(j);
  // omega = M dq/dt, a = P q; by power balance tau . omega = Q . da/dt, so tau = M^-T P^T Q.
  const Eigen::Matrix3d& M_inv = q_rate_from_w;
  const Eigen::Vector3d a_dot = P * (M_inv * omega_rel_child_rad_s);
  const Eigen::Vector3d generalized = P.transpose() * anatomical_moment_Nm(r, P * q_rad, a_dot);
  Eigen::Vector3d torque = M_inv.transpose() * generalized;
  torque -= r.damping_Nms_per_rad * omega_rel_child_rad_s;
  if (r.friction_Nm > 0) {
    const double speed = omega_rel_child_rad_s.norm();
    const double ws = r.friction_speed_rad_per_s;
    torque -= r.friction_Nm * omega_rel_child_rad_s / std::sqrt(speed * speed + ws * ws);
  }
  return torque;
}

SimilarityScale similarity_scale(double mass_ratio) {
  const double length = std::cbrt(mass_ratio);
  return {length, mass_ratio, mass_ratio * length};
}

JointResistance scaled_joint_resistance(const JointResistance& r, double mass_ratio) {
  const SimilarityScale k = similarity_scale(mass_ratio);
  JointResistance s = r;
  for (AxisResistance& a : s.axes) {
    a.stiffness_Nm_per_rad *= k.moment;
    for (StopEnd& end : a.stop) end.moment_Nm *= k.moment;
  }
  s.damping_Nms_per_rad *= k.damping;
  s.friction_Nm *= k.moment;
  s.friction_speed_rad_per_s /= k.length;
  s.stop_max_moment_Nm *= k.moment;
  s.stop_damping_time_s *= k.length;
  s.slide_stiffness_N_per_m *= k.length;
  s.slide_damping_Ns_per_m *= k.length * k.length;
  return s;
}

double effective_damping_Nms_per_rad(const JointResistance& r) {
  return r.damping_Nms_per_rad + r.friction_Nm / r.friction_speed_rad_per_s;
}

double stop_inertia_kg_m2(const body::BodyModel& model, body::Joint j, const JointResistance& r,
                          int axis, int end) {
  const double own = joint_axis_inertia_kg_m2(model, j, axis);
  const LimitShift& s = r.axes[axis].shift[end];
  if (s.axis < 0) return own;
  return 1 / (1 / own + s.slope() * s.slope() / joint_axis_inertia_kg_m2(model, j, s.axis));
}

std::array<JointResistance, body::kJointCount> with_stop_damping_caps(
    std::array<JointResistance, body::kJointCount> r, const body::BodyModel& model, double dt_s) {
  for (const body::JointModel& jm : model.joints) {
    JointResistance& j = r[static_cast<std::size_t>(body::index_of(jm.joint))];
    for (int axis = 0; axis < 3; ++axis) {
      double cap = INFINITY;
      for (int end = 0; end < 2; ++end)
        cap = std::min(
            cap, std::max(0.0, kDampingStabilityLimit *
                                       stop_inertia_kg_m2(model, jm.joint, j, axis, end) / dt_s -
                                   j.damping_Nms_per_rad));
      j.axes[axis].stop_damping_cap_Nms_per_rad = cap;
    }
  }
  return r;
}

}  // namespace occsim::engine
