#include "engine/maneuver_summary.h"

#include <algorithm>
#include <cmath>

#include "engine/so3.h"

namespace occsim::engine {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// Returns the base position at time t by linear interpolation between samples.
Eigen::Vector3d base_position_at(const RunStatistics& s, double t) {
  const std::vector<double>& times = s.sample_time_s;
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it == times.begin()) return s.p_W_base_sample_m.front();
  if (it == times.end()) return s.p_W_base_sample_m.back();
  const std::size_t i = static_cast<std::size_t>(it - times.begin());
  const double f = (t - times[i - 1]) / (times[i] - times[i - 1]);
  return (1 - f) * s.p_W_base_sample_m[i - 1] + f * s.p_W_base_sample_m[i];
}

}  // namespace

std::optional<double> mean_speed_over_last_cycles(const RunStatistics& s,
                                                  const PrescribedMotion& motion,
                                                  const Eigen::Vector3d& direction_W) {
  const double period = motion.period_s();
  if (period <= 0 || s.sample_time_s.empty()) return std::nullopt;
  // A cycle counts as complete if the samples reach its end (to a millionth of a cycle).
  const double end_of_samples = s.sample_time_s.back();
  const int completed = std::min(static_cast<int>(std::floor(end_of_samples / period + 1e-6)),
                                 static_cast<int>(std::lround(motion.end_s() / period)));
  if (completed < 1) return std::nullopt;
  const int used = std::max(1, completed / 2);
  const double t_end = completed * period;
  const double t_start = (completed - used) * period;
  const Eigen::Vector3d travel = base_position_at(s, t_end) - base_position_at(s, t_start);
  return travel.dot(direction_W) / (t_end - t_start);
}

std::vector<SummaryValue> maneuver_summary(const RunResult& run,
                                           const PrescribedMotion& motion) {
  const RunStatistics& s = run.statistics;
  const Eigen::Vector3d turn =
      kDegPerRad * rotation_vector(s.R_W_base_start.transpose() * s.R_W_base_end);
  std::optional<double> drift;
  if (s.max_segment_angular_momentum_Nms > 0)
    drift = s.max_angular_momentum_Nms / s.max_segment_angular_momentum_Nms;
  // The head lies toward -z of the starting body frame: a swimmer's forward direction.
  const Eigen::Vector3d head_direction_W = -s.R_W_base_start.col(2);
  return {
      {"yaw_deg", turn.x()},
      {"pitch_deg", turn.y()},
      {"roll_deg", turn.z()},
      {"angular_momentum_drift_ratio", drift},
      {"angular_momentum_max_Nms", s.max_angular_momentum_Nms},
      {"linear_momentum_max_Ns", s.max_linear_momentum_Ns},
      {"com_displacement_max_m", s.max_com_displacement_m},
      {"torso_speed_mps", mean_speed_over_last_cycles(s, motion, head_direction_W)},
  };
}

}  // namespace occsim::engine
