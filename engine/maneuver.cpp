#include "engine/maneuver.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/smith_kane.h"

namespace occsim::engine {
namespace {

// Two angles within this distance count as the same pose when checking that a repeated or
// reversed maneuver closes (1e-6 rad is far below any anatomical resolution).
constexpr double kClosureToleranceRad = 1e-6;

double period_of(const Maneuver& m) {
  if (m.period_s > 0) return m.period_s;
  double end = 0;
  for (const MotionPhase& p : m.phases) end = std::max(end, p.end_s);
  return end;
}

std::vector<int> phases_of(const Maneuver& m, body::Joint j) {
  std::vector<int> idx;
  for (std::size_t i = 0; i < m.phases.size(); ++i)
    if (m.phases[i].joint == j) idx.push_back(static_cast<int>(i));
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int a, int b) { return m.phases[a].start_s < m.phases[b].start_s; });
  return idx;
}

Eigen::Vector3d apply_targets(Eigen::Vector3d angles, const MotionPhase& p) {
  for (int i = 0; i < 3; ++i)
    if (p.target_rad[i]) angles[i] = *p.target_rad[i];
  return angles;
}

std::string seconds(double t) {
  std::ostringstream s;
  s << t << " s";
  return s.str();
}

}  // namespace

std::vector<ManeuverProblem> find_maneuver_problems(
    const Maneuver& m, const std::array<Eigen::Vector3d, body::kJointCount>& initial_angles_rad) {
  std::vector<ManeuverProblem> problems;
  for (std::size_t i = 0; i < m.phases.size(); ++i) {
    const MotionPhase& p = m.phases[i];
    if (!(p.start_s >= 0))
      problems.push_back({static_cast<int>(i), "start_s",
                          seconds(p.start_s) + " is before the start (allowed: >= 0 s)"});
    if (!(p.end_s > p.start_s))
      problems.push_back({static_cast<int>(i), "end_s",
                          seconds(p.end_s) + " does not come after start_s = " +
                              seconds(p.start_s) + " (allowed: > start_s)"});
  }
  if (m.repeat < 1)
    problems.push_back({-1, "repeat", std::to_string(m.repeat) + " (allowed: 1 or more)"});
  double last_end = 0;
  for (const MotionPhase& p : m.phases) last_end = std::max(last_end, p.end_s);
  if (m.period_s != 0 && m.period_s < last_end)
    problems.push_back({-1, "period_s",
                        seconds(m.period_s) + " is shorter than the last phase, which ends at " +
                            seconds(last_end) +
                            " (allowed: 0 for automatic, or >= " + seconds(last_end) + ")"});
  if (!problems.empty()) return problems;

  for (body::Joint j : body::all_joints()) {
    const std::vector<int> idx = phases_of(m, j);
    Eigen::Vector3d angles = initial_angles_rad[body::index_of(j)];
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const MotionPhase& p = m.phases[idx[k]];
      if (k > 0 && p.start_s < m.phases[idx[k - 1]].end_s)
        problems.push_back({idx[k], "start_s",
                            seconds(p.start_s) + " overlaps the previous move of " +
                                std::string(body::name_of(j)) + ", which ends at " +
                                seconds(m.phases[idx[k - 1]].end_s) +
                                " (allowed: phases of one joint one after another)"});
      angles = apply_targets(angles, p);
    }
    if (m.gait.stride_s > 0 && is_gait_joint(j) && !idx.empty())
      problems.push_back({idx.front(), "joints",
                          std::string(body::name_of(j)) +
                              " walks with the gait (allowed: phases of joints other than the "
                              "hips, knees and ankles)"});
    const bool cyclic = m.repeat > 1 || m.reverse;
    if (cyclic && !idx.empty() &&
        (angles - initial_angles_rad[body::index_of(j)]).cwiseAbs().maxCoeff() >
            kClosureToleranceRad)
      problems.push_back({idx.back(), "joint",
                          std::string(body::name_of(j)) +
                              " ends the cycle away from its starting angles, so the maneuver "
                              "cannot be repeated or reversed (allowed: every driven joint "
                              "returns to its starting angles)"});
  }
  return problems;
}

PrescribedMotion::PrescribedMotion(
    const Maneuver& m, const std::array<Eigen::Vector3d, body::kJointCount>& initial_angles_rad)
    : initial_rad_(initial_angles_rad),
      period_s_(period_of(m)),
      repeat_(m.repeat),
      reverse_(m.reverse) {
  for (body::Joint j : body::all_joints()) {
    Eigen::Vector3d angles = initial_angles_rad[body::index_of(j)];
    for (int i : phases_of(m, j)) {
      const MotionPhase& p = m.phases[i];
      const Eigen::Vector3d to = apply_targets(angles, p);
      moves_[body::index_of(j)].push_back({p.start_s, p.end_s, angles, to});
      angles = to;
    }
    driven_[body::index_of(j)] = m.hold_other_joints || !moves_[body::index_of(j)].empty();
  }
  if (m.gait.stride_s > 0) {
    gait_ = GaitCycle(m.gait);
    walks_ = true;
    for (body::Joint j : body::all_joints())
      if (is_gait_joint(j)) driven_[body::index_of(j)] = true;
  }
}

JointTarget PrescribedMotion::forward_target(body::Joint j, double t_cycle_s) const {
  JointTarget target{initial_rad_[body::index_of(j)], Eigen::Vector3d::Zero()};
  for (const Move& move : moves_[body::index_of(j)]) {
    if (t_cycle_s < move.start_s) break;
    const double span = move.end_s - move.start_s;
    const double tau = (t_cycle_s - move.start_s) / span;
    const Eigen::Vector3d delta = move.to_rad - move.from_rad;
    target.angles_rad = move.from_rad + smith_kane_fraction(tau) * delta;
    target.rates_rad_s = smith_kane_fraction_rate(tau) / span * delta;
  }
  return target;
}

JointTarget PrescribedMotion::target(body::Joint j, double t_s) const {
  if (walks_ && is_gait_joint(j)) {
    JointTarget walking{initial_rad_[body::index_of(j)], Eigen::Vector3d::Zero()};
    const auto [flexion_rad, rate_rad_s] = gait_.flexion(j, t_s, walking.angles_rad.x());
    walking.angles_rad.x() = flexion_rad;
    walking.rates_rad_s.x() = rate_rad_s;
    if (j == body::Joint::r_hip || j == body::Joint::l_hip) {
      const auto [abduction_rad, abduction_rate] = gait_.abduction(j, t_s, walking.angles_rad.y());
      walking.angles_rad.y() = abduction_rad;
      walking.rates_rad_s.y() = abduction_rate;
    }
    return walking;
  }
  if (period_s_ <= 0) return forward_target(j, 0);
  const double cycle = std::floor(t_s / period_s_);
  // After the last cycle the joint holds the pose in which the cycles end.
  double t_cycle = cycle >= repeat_ ? period_s_ : t_s - cycle * period_s_;
  if (t_s < 0) t_cycle = 0;
  if (!reverse_) return forward_target(j, t_cycle);
  JointTarget back = forward_target(j, period_s_ - t_cycle);
  back.rates_rad_s = -back.rates_rad_s;
  return back;
}

}  // namespace occsim::engine
