#include "engine/gait_cycle.h"

#include <cmath>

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
      sways_(!table.sway_m.empty()),
      leg_length_m_(table.leg_length_m),
      stride_s_(table.stride_s) {
  if (!sways_) return;
  std::vector<double> at;
  for (std::size_t k = 0; k < table.sway_m.size(); ++k)
    at.push_back(static_cast<double>(k) / static_cast<double>(table.sway_m.size()));
  sway_ = PeriodicSpline(at, table.sway_m, 1);
}

std::array<double, 2> GaitCycle::blend(double t_s) const {
  const double tau = t_s / stride_s_;
  return {smith_kane_fraction(tau), smith_kane_fraction_rate(tau) / stride_s_};
}

std::array<double, 2> GaitCycle::flexion(Joint j, double t_s, double q0_rad) const {
  if (t_s <= 0) return {q0_rad, 0};
  const auto [curve, left] = curve_of(j);
  const double f = t_s / stride_s_ + 0.5 * left;
  const double c = curves_[curve].value(f);
  const double c_rate = curves_[curve].slope(f) / stride_s_;
  const auto [r, r_rate] = blend(t_s);
  return {q0_rad + r * (c - q0_rad), r_rate * (c - q0_rad) + r * c_rate};
}

std::array<double, 2> GaitCycle::sway(double t_s) const {
  if (!sways_ || t_s <= 0) return {0, 0};
  const double f = t_s / stride_s_;
  const auto [r, r_rate] = blend(t_s);
  return {r * sway_.value(f), r_rate * sway_.value(f) + r * sway_.slope(f) / stride_s_};
}

std::array<double, 2> GaitCycle::abduction(Joint j, double t_s, double q0_rad) const {
  const auto [u, u_rate] = sway(t_s);
  // theta = atan(u / L), d theta / dt = L u' / (L^2 + u^2); the right hip adducts for a shift
  // to the right, the left abducts.
  const double L = leg_length_m_;
  const double sign = j == Joint::r_hip ? -1.0 : 1.0;
  return {q0_rad + sign * std::atan2(u, L), sign * L * u_rate / (L * L + u * u)};
}

}  // namespace occsim::engine
