#include "body/tray_posture.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace occsim::body {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

double distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm(); }

// Returns the hand angle(s) that put the tray at height h for theta1, theta2 (0, 1 or 2).
std::vector<double> hand_angles(const TrayArm& arm, double h, double t1, double t2) {
  const double s =
      (h - arm.length_m[0] * std::sin(t1) - arm.length_m[1] * std::sin(t2)) / arm.length_m[2];
  if (std::abs(s) > 1) return {};
  return {std::asin(s), kPi - std::asin(s)};
}

bool in_ranges(const ArmLimits& limits, const std::array<double, 3>& flexion) {
  for (int i = 0; i < 3; ++i)
    if (flexion[i] < limits.min_flexion_rad[i] || flexion[i] > limits.max_flexion_rad[i])
      return false;
  return true;
}

}  // namespace

TrayArm right_arm(const BodyModel& model) {
  const JointModel& shoulder = model.joint(Joint::r_shoulder);
  const JointModel& elbow = model.joint(Joint::r_elbow);
  const JointModel& wrist = model.joint(Joint::r_wrist);
  TrayArm arm;
  arm.mass_kg = {model.segment(Segment::r_upper_arm).mass_kg,
                 model.segment(Segment::r_forearm).mass_kg, model.segment(Segment::r_hand).mass_kg};
  arm.length_m = {distance(elbow.pivot_in_parent_m, shoulder.pivot_in_child_m),
                  distance(wrist.pivot_in_parent_m, elbow.pivot_in_child_m),
                  wrist.pivot_in_child_m.norm()};
  arm.com_from_joint_m = {shoulder.pivot_in_child_m.norm(), elbow.pivot_in_child_m.norm(),
                          wrist.pivot_in_child_m.norm()};
  return arm;
}

TrayPosture tray_posture_at(const TrayArm& arm, const ArmLimits& limits, double load_kg, double g,
                            const std::array<double, 3>& theta) {
  const auto& m = arm.mass_kg;
  const auto& l = arm.length_m;
  const auto& r = arm.com_from_joint_m;
  const double load_N = load_kg * g;
  TrayPosture p;
  p.theta_rad = theta;
  p.flexion_rad = {theta[0] + 0.5 * kPi, theta[1] - theta[0], theta[2] - theta[1]};
  p.moment_Nm[2] = (m[2] * g + load_N) * r[2] * std::cos(theta[2]);
  p.moment_Nm[1] =
      p.moment_Nm[2] + (m[1] * g * r[1] + (m[2] * g + load_N) * l[1]) * std::cos(theta[1]);
  p.moment_Nm[0] =
      p.moment_Nm[1] + (m[0] * g * r[0] + ((m[1] + m[2]) * g + load_N) * l[0]) * std::cos(theta[0]);
  for (int i = 0; i < 3; ++i)
    p.stress_ratio = std::max(p.stress_ratio, std::abs(p.moment_Nm[i]) / limits.strength_Nm[i]);
  return p;
}

std::optional<TrayPosture> best_tray_posture(const TrayArm& arm, const ArmLimits& limits,
                                             double load_kg, double g, double height_m,
                                             double reach_m) {
  const auto& l = arm.length_m;
  std::optional<TrayPosture> best;
  // Returns whether the posture at (theta1, theta2), with either hand angle, improves on best.
  const auto consider = [&](double t1, double t2) {
    for (double t3 : hand_angles(arm, height_m, t1, t2)) {
      const TrayPosture p = tray_posture_at(arm, limits, load_kg, g, {t1, t2, t3});
      const double ahead_m = l[0] * std::cos(t1) + l[1] * std::cos(t2) + l[2] * std::cos(t3);
      if (in_ranges(limits, p.flexion_rad) && ahead_m >= reach_m &&
          (!best || p.stress_ratio < best->stress_ratio))
        best = p;
    }
  };
  // A 1 degree grid over the shoulder's and elbow's ranges, then three finer grids around the
  // best (a tenth of the step each time, to 0.001 degree).
  const double t1_lo = limits.min_flexion_rad[0] - 0.5 * kPi;
  const double t1_hi = limits.max_flexion_rad[0] - 0.5 * kPi;
  for (double t1 = t1_lo; t1 <= t1_hi; t1 += kDeg)
    for (double e = limits.min_flexion_rad[1]; e <= limits.max_flexion_rad[1]; e += kDeg)
      consider(t1, t1 + e);
  for (double step = 0.1 * kDeg; best && step >= 0.001 * kDeg - 1e-15; step *= 0.1) {
    const double c1 = best->theta_rad[0], c2 = best->theta_rad[1];
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) consider(c1 + i * step, c2 + j * step);
  }
  return best;
}

}  // namespace occsim::body
