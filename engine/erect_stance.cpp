#include "engine/erect_stance.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace occsim::engine {
namespace {

constexpr std::size_t kHoldWords = 13;  // one LinkDrive's state words

}  // namespace

ErectStance::ErectStance(const body::BodyModel& model, const Articulation& a) {
  for (body::Segment s :
       {body::Segment::lower_torso, body::Segment::r_foot, body::Segment::l_foot}) {
    LinkDriveSpec hold;
    hold.link = a.link_of(s);
    hold.path = {{0.0}, {0.0}, {0.0}, {0.0}, {0.0}};  // held where it is
    hold.name = std::string(body::name_of(s)) + "_hold";
    hold.start_s = -std::numeric_limits<double>::infinity();
    holds_.emplace_back(a, hold);
    links_.push_back(hold.link);
  }
  for (body::Segment foot : {body::Segment::r_foot, body::Segment::l_foot})
    heel_radius_m_.push_back(std::get<body::Frustum>(model.segment(foot).solid).proximal_radius_m);
  for (body::Joint shoulder : {body::Joint::r_shoulder, body::Joint::l_shoulder}) {
    const int k = a.link_of(shoulder);
    shoulders_.push_back({k, a.links[static_cast<std::size_t>(k)].pivot_in_child_m});
  }
}

void ErectStance::add_loads(const BodyState& state, Loads& loads) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment_W = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> f(holds_.size()), tau(holds_.size());
  for (std::size_t i = 0; i < holds_.size(); ++i) {
    const int k = links_[i];
    const Eigen::Vector3d f0 = loads.force_W_N[k], t0 = loads.torque_W_Nm[k];
    holds_[i].add_loads(state, loads);
    f[i] = loads.force_W_N[k] - f0;
    tau[i] = loads.torque_W_Nm[k] - t0;
    force += f[i];
  }
  // O: below the shoulders' midpoint, on the soles' plane (the feet's anchors: holds 1 and 2).
  double soles_z_m = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < heel_radius_m_.size(); ++i)
    soles_z_m = std::max(soles_z_m, holds_[i + 1].anchor_W_m().z() + heel_radius_m_[i]);
  double shoulders_x_m = 0;
  for (const auto& [k, pivot] : shoulders_)
    shoulders_x_m += (state.links[k].p_WScm_m + state.links[k].R_WS * pivot).x() /
                     static_cast<double>(shoulders_.size());
  const Eigen::Vector3d O(shoulders_x_m, 0.0, soles_z_m);
  for (std::size_t i = 0; i < holds_.size(); ++i)
    moment_W += (state.links[links_[i]].p_WScm_m - O).cross(f[i]) + tau[i];
  h_N_ = force.x();
  v_N_ = -force.z();
  d_m_ = moment_W.y() / v_N_;
}

std::vector<std::string> ErectStance::channel_names() const {
  return {"reaction_horizontal_N", "reaction_vertical_N", "reaction_line_m"};
}

void ErectStance::channel_values(std::vector<double>& out) const {
  out.insert(out.end(), {h_N_, v_N_, d_m_});
}

std::vector<double> ErectStance::state_words() const {
  std::vector<double> words;
  for (const LinkDrive& h : holds_)
    for (double w : h.state_words()) words.push_back(w);
  return words;
}

bool ErectStance::restore_state_words(const std::vector<double>& words) {
  if (words.size() != kHoldWords * holds_.size()) return false;
  std::vector<LinkDrive> restored = holds_;
  for (std::size_t i = 0; i < restored.size(); ++i) {
    const auto from = words.begin() + static_cast<std::ptrdiff_t>(kHoldWords * i);
    if (!restored[i].restore_state_words({from, from + kHoldWords})) return false;
  }
  holds_ = std::move(restored);
  return true;
}

std::vector<SummaryValue> reaction_summary(const Channels& channels, const body::BodyModel& model) {
  const std::vector<double> h = channels.column_values("reaction_horizontal_N");
  const std::vector<double> v = channels.column_values("reaction_vertical_N");
  const std::vector<double> d = channels.column_values("reaction_line_m");
  if (h.empty()) return {};
  double h_peak = 0;
  for (double x : h) h_peak = std::max(h_peak, std::abs(x));
  double d_max = -std::numeric_limits<double>::infinity();
  for (double x : d)
    if (std::isfinite(x)) d_max = std::max(d_max, x);
  return {
      {"reaction_horizontal_peak_N", h_peak},
      {"reaction_vertical_min_N", *std::min_element(v.begin(), v.end())},
      {"reaction_vertical_max_N", *std::max_element(v.begin(), v.end())},
      {"reaction_line_max_m", std::isfinite(d_max) ? std::optional<double>(d_max) : std::nullopt},
      {"foot_length_m", body::axial_length_m(model.segment(body::Segment::r_foot).solid)}};
}

}  // namespace occsim::engine
