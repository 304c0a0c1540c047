#include "engine/walking_ground.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace occsim::engine {
namespace {

constexpr body::Segment kFeet[2] = {body::Segment::r_foot, body::Segment::l_foot};
constexpr const char* kFootNames[2] = {"r_foot", "l_foot"};

LinkDriveSpec hold_spec(const Articulation& a, const WalkPlan& plan) {
  LinkDriveSpec hold;
  hold.link = a.link_of(body::Segment::lower_torso);
  hold.name = "pelvis_hold";
  // From the start of settling: the body stands in the plan's first pose until t = 0.
  hold.start_s = -std::numeric_limits<double>::infinity();
  const Eigen::Vector3d& p0 = plan.samples.front().p_base_W_m;
  for (std::size_t i = 0; i < plan.samples.size(); ++i) {
    const Eigen::Vector3d d = plan.samples[i].p_base_W_m - p0;
    hold.path.time_s.push_back(plan.dt_s * static_cast<double>(i));
    hold.path.dx_m.push_back(d.x());
    hold.path.dy_m.push_back(d.y());
    hold.path.dz_m.push_back(d.z());
    hold.path.pitch_rad.push_back(0);
  }
  return hold;
}

}  // namespace

WalkingGround::WalkingGround(const Articulation& a, WalkPlan plan, double weight_N)
    : plan_(std::move(plan)),
      weight_N_(weight_N),
      feet_{a.link_of(kFeet[0]), a.link_of(kFeet[1])},
      base_(a.link_of(body::Segment::lower_torso)),
      hold_(a, hold_spec(a, plan_)),
      now_(plan_.samples.front()) {}

void WalkingGround::add_loads(const BodyState& state, Loads& loads) {
  now_ = plan_.at(state.time_s);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(feet_[i]);
    const Eigen::Vector3d& F = now_.force_W_N[i];
    loads.force_W_N[k] += F;
    loads.torque_W_Nm[k] += (now_.cop_W_m[i] - state.links[k].p_WScm_m).cross(F) +
                            now_.free_moment_Nm[i] * Eigen::Vector3d::UnitZ();
  }
  const auto b = static_cast<std::size_t>(base_);
  const Eigen::Vector3d f0 = loads.force_W_N[b], t0 = loads.torque_W_Nm[b];
  hold_.add_loads(state, loads);
  hold_force_W_N_ = loads.force_W_N[b] - f0;
  hold_torque_W_Nm_ = loads.torque_W_Nm[b] - t0;
}

std::vector<std::string> WalkingGround::channel_names() const {
  std::vector<std::string> n;
  for (const char* quantity : {"_vertical_bw", "_forward_bw", "_cop_x_m", "_gap_mm"})
    for (const char* foot : kFootNames) n.push_back(std::string(foot) + quantity);
  for (const char* c : {"pelvis_hold_vertical_bw", "pelvis_hold_forward_bw", "pelvis_hold_roll_Nm",
                        "pelvis_hold_pitch_Nm"})
    n.push_back(c);
  for (const std::string& c : hold_.channel_names()) n.push_back(c);
  return n;
}

void WalkingGround::channel_values(std::vector<double>& out) const {
  const WalkSample& s = now_;
  out.insert(out.end(), {-s.force_W_N[0].z() / weight_N_, -s.force_W_N[1].z() / weight_N_,
                         s.force_W_N[0].x() / weight_N_, s.force_W_N[1].x() / weight_N_,
                         s.cop_W_m[0].x(), s.cop_W_m[1].x(), 1000 * s.gap_m[0], 1000 * s.gap_m[1]});
  out.insert(out.end(), {-hold_force_W_N_.z() / weight_N_, hold_force_W_N_.x() / weight_N_,
                         hold_torque_W_Nm_.x(), hold_torque_W_Nm_.y()});
  hold_.channel_values(out);
}

std::vector<SummaryValue> add_walking_channels(Channels& c, const body::BodyModel& model,
                                               const GaitTable& gait, double gravity_mps2) {
  const double weight_N = model.mass_kg * gravity_mps2, stride_s = gait.stride_s;
  const std::vector<double> time = c.column_values("time_s");
  const std::vector<double> right_foot = c.column_values("r_foot_vertical_bw");
  if (right_foot.empty() || time.empty()) return {};
  using body::Joint;
  std::vector<std::pair<std::string, std::vector<double>>> added;
  for (Joint j :
       {Joint::r_hip, Joint::l_hip, Joint::r_knee, Joint::l_knee, Joint::r_ankle, Joint::l_ankle}) {
    const std::string joint(body::name_of(j));
    const std::string child(body::name_of(model.joint(j).child));
    const std::vector<double> fx = c.column_values(joint + "_Fx_N");
    const std::vector<double> fy = c.column_values(joint + "_Fy_N");
    const std::vector<double> fz = c.column_values(joint + "_Fz_N");
    const std::vector<double> qw = c.column_values(child + "_qw");
    const std::vector<double> qx = c.column_values(child + "_qx");
    const std::vector<double> qy = c.column_values(child + "_qy");
    const std::vector<double> qz = c.column_values(child + "_qz");
    if (fx.empty() || qw.empty()) continue;
    std::vector<double> vertical(time.size());
    for (std::size_t i = 0; i < time.size(); ++i) {
      const Eigen::Quaterniond q(qw[i], qx[i], qy[i], qz[i]);
      // The force on the distal body, in W; W z points down, so its z is the downward push.
      vertical[i] = (q * Eigen::Vector3d(fx[i], fy[i], fz[i])).z() / weight_N;
    }
    added.emplace_back(joint + "_vertical_bw", std::move(vertical));
  }
  // The last whole stride: [t0, t1], from a right heel strike to the next.
  const double strides = std::floor(time.back() / stride_s + 1e-9);
  const double t0 = (strides - 1) * stride_s, t1 = strides * stride_s;
  auto in_stride = [&](std::size_t i) { return time[i] >= t0 - 1e-9 && time[i] <= t1 + 1e-9; };
  auto peak_of = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double p = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < time.size(); ++i)
      if (in_stride(i)) p = std::max({p, a[i], b[i]});
    return p;
  };
  auto column_of = [&](const std::string& name) {
    for (const auto& [n, v] : added)
      if (n == name) return v;
    return c.column_values(name);
  };
  std::vector<SummaryValue> summary;
  if (strides < 1) return summary;
  summary.push_back(
      {"foot_vertical_peak_bw", peak_of(right_foot, c.column_values("l_foot_vertical_bw"))});
  summary.push_back({"knee_vertical_peak_bw",
                     peak_of(column_of("r_knee_vertical_bw"), column_of("l_knee_vertical_bw"))});
  summary.push_back({"hip_vertical_peak_bw",
                     peak_of(column_of("r_hip_vertical_bw"), column_of("l_hip_vertical_bw"))});
  // The right foot's stance in that stride, split at its middle: a peak in each half (loading
  // response, push-off), the valley between them.
  const double stance_s = gait.toe_off_fraction * stride_s;
  std::size_t first = 0, second = 0;
  double first_peak = -1, second_peak = -1;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double since = time[i] - t0;
    if (since < 0 || since >= stance_s) continue;
    double& peak = since < 0.5 * stance_s ? first_peak : second_peak;
    if (right_foot[i] > peak) {
      peak = right_foot[i];
      (since < 0.5 * stance_s ? first : second) = i;
    }
  }
  double valley = std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i <= second; ++i) valley = std::min(valley, right_foot[i]);
  summary.push_back({"foot_vertical_valley_bw", valley});
  summary.push_back({"stride_time_s", stride_s});
  summary.push_back({"stride_start_s", t0});
  double residual = 0, pitch = 0;
  const std::vector<double> hold = c.column_values("pelvis_hold_vertical_bw");
  const std::vector<double> hold_pitch = c.column_values("pelvis_hold_pitch_Nm");
  for (std::size_t i = 0; i < time.size(); ++i)
    if (in_stride(i)) {
      residual = std::max(residual, std::abs(hold[i]));
      pitch = std::max(pitch, std::abs(hold_pitch[i]));
    }
  summary.push_back({"pelvis_hold_peak_bw", residual});
  summary.push_back({"pelvis_hold_pitch_peak_Nm", pitch});
  const std::vector<double> x = c.column_values("lower_torso_x_m");
  if (!x.empty()) {
    std::size_t i0 = 0, i1 = 0;
    for (std::size_t i = 0; i < time.size(); ++i)
      if (in_stride(i)) {
        if (i0 == 0) i0 = i;
        i1 = i;
      }
    const double length = x[i1] - x[i0];
    summary.push_back({"stride_length_m", length});
    summary.push_back({"walking_speed_mps", length / stride_s});
  }
  c.add_columns(added);
  return summary;
}

}  // namespace occsim::engine
