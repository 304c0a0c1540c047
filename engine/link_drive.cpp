#include "engine/link_drive.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/linear_table.h"
#include "engine/so3.h"

namespace occsim::engine {
namespace {

// Half the span (s) of the central differences that give the targets' rates.
constexpr double kRateHalfSpan_s = 5e-5;
// The smoothed path's sample interval and its moving average's half width, in samples (5 ms).
constexpr double kSample_s = 1e-4;
constexpr int kHalfWindow = 25;

// Returns the table y(t) resampled at kSample_s from its first time to its last and averaged
// over 2 kHalfWindow + 1 samples, held at its end values beyond them.
std::vector<double> smoothed(const std::vector<double>& time_s, const std::vector<double>& y,
                             std::size_t samples) {
  std::vector<double> at(samples), out(samples);
  for (std::size_t i = 0; i < samples; ++i)
    at[i] = linear_table_clamped(time_s, y, time_s.front() + kSample_s * static_cast<double>(i));
  for (std::size_t i = 0; i < samples; ++i) {
    double sum = 0;
    for (int j = -kHalfWindow; j <= kHalfWindow; ++j) {
      const long k = std::clamp(static_cast<long>(i) + j, 0L, static_cast<long>(samples) - 1);
      sum += at[static_cast<std::size_t>(k)];
    }
    out[i] = sum / (2 * kHalfWindow + 1);
  }
  return out;
}

}  // namespace

LinkDrive::LinkDrive(const Articulation& a, LinkDriveSpec spec)
    : spec_(std::move(spec)),
      mass_kg_(a.links.at(spec_.link).mass_kg),
      inertia_S_kg_m2_(a.links.at(spec_.link).principal_inertia_kg_m2) {
  const PrescribedPath& p = spec_.path;
  const std::size_t samples =
      static_cast<std::size_t>(std::ceil((p.time_s.back() - p.time_s.front()) / kSample_s)) + 1;
  for (std::size_t i = 0; i < samples; ++i)
    smooth_.time_s.push_back(p.time_s.front() + kSample_s * static_cast<double>(i));
  smooth_.dx_m = smoothed(p.time_s, p.dx_m, samples);
  smooth_.dy_m = smoothed(p.time_s, p.dy_m, samples);
  smooth_.dz_m = smoothed(p.time_s, p.dz_m, samples);
  smooth_.pitch_rad = smoothed(p.time_s, p.pitch_rad, samples);
}

Eigen::Vector3d LinkDrive::displacement_W_m(double t) const {
  const PrescribedPath& p = smooth_;
  return {linear_table_clamped(p.time_s, p.dx_m, t), linear_table_clamped(p.time_s, p.dy_m, t),
          linear_table_clamped(p.time_s, p.dz_m, t)};
}

double LinkDrive::pitch_rad(double t) const {
  return linear_table_clamped(smooth_.time_s, smooth_.pitch_rad, t);
}

void LinkDrive::add_loads(const BodyState& state, Loads& loads) {
  const double t = state.time_s;
  if (t < spec_.start_s) return;
  const LinkState& ls = state.links[spec_.link];
  const Eigen::Vector3d r_W = ls.R_WS * spec_.point_S_m;
  if (!started_) {
    p0_W_m_ = ls.p_WScm_m + r_W;
    R0_WS_ = ls.R_WS;
    started_ = true;
  }
  const double h = kRateHalfSpan_s;
  const Eigen::Vector3d p_target = p0_W_m_ + displacement_W_m(t);
  const Eigen::Vector3d v_target = (displacement_W_m(t + h) - displacement_W_m(t - h)) / (2 * h);
  const Eigen::Matrix3d R_target =
      Eigen::AngleAxisd(pitch_rad(t), Eigen::Vector3d::UnitY()).toRotationMatrix() * R0_WS_;
  const Eigen::Vector3d w_target(0, (pitch_rad(t + h) - pitch_rad(t - h)) / (2 * h), 0);
  const double w = 2 * M_PI * spec_.frequency_hz, c = 2 * spec_.damping_ratio * w;
  // The centre of mass's target, where P's target puts it at the target orientation: the force
  // acts there, uncoupled from the torque (a force at P would stiffen the rotation by m |r|^2 / I
  // on top of the torque's own and, explicit, go unstable).
  const Eigen::Vector3d r_target_W = R_target * spec_.point_S_m;
  const Eigen::Vector3d e_p = p_target - r_target_W - ls.p_WScm_m;
  const Eigen::Vector3d e_v = v_target - w_target.cross(r_target_W) - ls.v_WScm_mps;
  const Eigen::Vector3d phi = rotation_vector(R_target * ls.R_WS.transpose());
  const Eigen::Matrix3d I_W = ls.R_WS * inertia_S_kg_m2_.asDiagonal() * ls.R_WS.transpose();
  loads.force_W_N[spec_.link] += mass_kg_ * (w * w * e_p + c * e_v);
  loads.torque_W_Nm[spec_.link] += I_W * (w * w * phi + c * (w_target - ls.w_WS_rad_s));
  error_m_ = (p_target - ls.p_WScm_m - r_W).norm();
  error_rad_ = phi.norm();
}

std::vector<double> LinkDrive::state_words() const {
  std::vector<double> w = {started_ ? 1.0 : 0.0, p0_W_m_.x(), p0_W_m_.y(), p0_W_m_.z()};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) w.push_back(R0_WS_(r, c));
  return w;
}

bool LinkDrive::restore_state_words(const std::vector<double>& w) {
  if (w.size() != 13 || (w[0] != 0 && w[0] != 1)) return false;
  started_ = w[0] == 1;
  p0_W_m_ = {w[1], w[2], w[3]};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R0_WS_(r, c) = w[static_cast<std::size_t>(4 + 3 * r + c)];
  return true;
}

std::vector<std::string> LinkDrive::channel_names() const {
  return {spec_.name + "_error_mm", spec_.name + "_error_deg"};
}

void LinkDrive::channel_values(std::vector<double>& out) const {
  out.push_back(1e3 * error_m_);
  out.push_back(error_rad_ * 180 / M_PI);
}

}  // namespace occsim::engine
