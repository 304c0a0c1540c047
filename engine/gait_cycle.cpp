#include "engine/gait_cycle.h"

#include "engine/smith_kane.h"

namespace occsim::engine {
namespace {

using body::Joint;

// Returns the curve of a leg joint (0 hip, 1 knee, 2 ankle) and whether it is the left leg's.
std::array<int, 2> curve_of(Joint j) {
  switch (j) {
    case Joint::r_hip:
      return {0, 0};
    case Joint::l_hip:
      return {0, 1};
    case Joint::r_knee:
      return {1, 0};
    case Joint::l_knee:
      return {1, 1};
    case Joint::r_ankle:
      return {2, 0};
    default:
      return {2, 1};  // l_ankle
  }
}

}  // namespace

bool is_gait_joint(Joint j) {
  return j == Joint::r_hip || j == Joint::l_hip || j == Joint::r_knee || j == Joint::l_knee ||
         j == Joint::r_ankle || j == Joint::l_ankle;
}

GaitCycle::GaitCycle(const GaitTable& table)
    : curves_{PeriodicSpline(table.fraction, table.hip_rad, 1),
              PeriodicSpline(table.fraction, table.knee_rad, 1),
              PeriodicSpline(table.fraction, table.ankle_rad, 1)},
      stride_s_(table.stride_s) {}

std::array<double, 2> GaitCycle::flexion(Joint j, double t_s, double q0_rad) const {
  if (t_s <= 0) return {q0_rad, 0};
  const auto [curve, left] = curve_of(j);
  const double f = t_s / stride_s_ + 0.5 * left;
  const double c = curves_[curve].value(f);
  const double c_rate = curves_[curve].slope(f) / stride_s_;
  const double tau = t_s / stride_s_;
  const double r = smith_kane_fraction(tau);
  const double r_rate = smith_kane_fraction_rate(tau) / stride_s_;
  return {q0_rad + r * (c - q0_rad), r_rate * (c - q0_rad) + r * c_rate};
}

}  // namespace occsim::engine
