#include "post/crash_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "post/cfc_filter.h"
#include "post/injury_criteria.h"
#include "post/recorded_quaternion.h"

namespace occsim::post {
namespace {

std::optional<double> peak(const std::vector<double>& x, double scale = 1) {
  if (x.empty()) return std::nullopt;
  return scale * *std::max_element(x.begin(), x.end());
}

std::vector<double> resultant(const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& z) {
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    r[i] = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
  return r;
}

// Returns the columns whose names end in `suffix`, in channel order.
std::vector<std::vector<double>> columns_ending(const Channels& c, const std::string& suffix) {
  std::vector<std::vector<double>> out;
  for (const std::string& n : c.names)
    if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(c.column_values(n));
  return out;
}

// The lap-belt force (N) at whose fall after the peak Haland & Nilson 1993 take the lap belt's
// angle to the pelvis.
constexpr double kLapBeltAngleForce_N = 3000;

class Post {
 public:
  explicit Post(Channels& c) : c_(c), t_(c.column_values("time_s")) {
    period_ = t_.size() > 1 ? t_[1] - t_[0] : 1;
  }
  double period() const { return period_; }
  const std::vector<double>& time() const { return t_; }

  // Adds name = CFC-filtered `source`; returns the filtered values (empty if no source).
  std::vector<double> filtered(const std::string& source, const std::string& name, double cfc) {
    const std::vector<double> raw = c_.column_values(source);
    if (raw.empty()) return raw;
    std::vector<double> y = cfc_filter(raw, period_, cfc);
    added_.emplace_back(name, y);
    return y;
  }
  // Adds the three filtered components and the resultant of an accelerometer; returns it.
  std::vector<double> accelerometer(const std::string& name, double cfc) {
    std::vector<double> xyz[3];
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
      xyz[i] = filtered(name + "_a" + axes[i] + "_unfiltered_g", name + "_a" + axes[i] + "_g", cfc);
    if (xyz[0].empty()) return {};
    std::vector<double> r = resultant(xyz[0], xyz[1], xyz[2]);
    added_.emplace_back(name + "_ar_g", r);
    return r;
  }
  // Adds belt_<span>_N, CFC 60, for every belt_<span>_unfiltered_N.
  void filter_belts() {
    const std::string suffix = "_unfiltered_N";
    const std::vector<std::string> names = c_.names;
    for (const std::string& n : names)
      if (n.rfind("belt_", 0) == 0 && n.size() > suffix.size() &&
          n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
        filtered(n, n.substr(0, n.size() - suffix.size()) + "_N", 60);
  }
  // Returns a recorded or an added column.
  std::vector<double> column(const std::string& n) const {
    for (const auto& a : added_)
      if (a.first == n) return a.second;
    return c_.column_values(n);
  }
  // Appends the added columns to the channels.
  void commit() { c_.add_columns(added_); }

 private:
  Channels& c_;
  std::vector<std::pair<std::string, std::vector<double>>> added_;
  std::vector<double> t_;
  double period_;
};

// Returns a segment's forward rotation (deg) from t = 0 in the vehicle's x-z plane: the turn of
// its long axis toward the head (the segment frame's -z, W = R_WS (0, 0, -1) from the recorded
// quaternion) from up toward forward (+x); empty without the segment's channels.
std::vector<double> forward_rotation_deg(const Post& post, const std::string& segment) {
  const std::vector<double> w = post.column(segment + "_qw"), x = post.column(segment + "_qx"),
                            y = post.column(segment + "_qy"), z = post.column(segment + "_qz");
  if (w.empty()) return {};
  std::vector<double> out(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    // The long axis toward the head, -(third column of R): forward -R_02, up R_22.
    const std::array<std::array<double, 3>, 3> R = rotation_WS({w[i], x[i], y[i], z[i]});
    out[i] = std::atan2(-R[0][2], R[2][2]) * (180 / M_PI);
  }
  const double start = out.front();
  for (double& a : out) a -= start;
  return out;
}

// Returns a segment's angular velocity about its own axes (rad/s: w_S = R_WS^T w_W from the
// recorded quaternion and angular velocity in W), each component at CFC `cfc`; empty without the
// segment's channels.
std::array<std::vector<double>, 3> own_angular_velocity_rad_s(const Post& post,
                                                              const std::string& segment,
                                                              double cfc) {
  const std::vector<double> w = post.column(segment + "_qw"), x = post.column(segment + "_qx"),
                            y = post.column(segment + "_qy"), z = post.column(segment + "_qz");
  const std::vector<double> ox = post.column(segment + "_wx_rad_s"),
                            oy = post.column(segment + "_wy_rad_s"),
                            oz = post.column(segment + "_wz_rad_s");
  std::array<std::vector<double>, 3> out;
  if (w.empty() || ox.empty()) return out;
  for (std::vector<double>& o : out) o.resize(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    // w_S: the dot products of the segment's axes (R_WS's columns) with w_W.
    const std::array<std::array<double, 3>, 3> R = rotation_WS({w[i], x[i], y[i], z[i]});
    for (int k = 0; k < 3; ++k) out[k][i] = R[0][k] * ox[i] + R[1][k] * oy[i] + R[2][k] * oz[i];
  }
  for (std::vector<double>& o : out) o = cfc_filter(o, post.period(), cfc);
  return out;
}

// Returns the largest of scale * x over both series.
std::optional<double> max_of(const std::vector<double>& a, const std::vector<double>& b,
                             double scale) {
  if (a.empty() && b.empty()) return std::nullopt;
  double m = -INFINITY;
  for (const auto* v : {&a, &b})
    for (double x : *v) m = std::max(m, scale * x);
  return m;
}

std::optional<double> signed_extreme(const std::vector<double>& x, double scale) {
  if (x.empty()) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return scale * (std::abs(*lo) > std::abs(*hi) ? *lo : *hi);
}

}  // namespace

std::vector<SummaryValue> add_crash_channels(Channels& c) {
  Post post(c);
  const double T = post.period();
  post.filtered("vehicle_ax_unfiltered_g", "vehicle_ax_g", 60);
  const std::vector<double> head = post.accelerometer("head", 1000);
  const std::vector<double> chest = post.accelerometer("chest", 180);
  const std::vector<double> pelvis = post.accelerometer("pelvis", 1000);
  // The mid-spine (T8) accelerometer of PMHS tests, filtered as the chest's (thoracic spine).
  const std::vector<double> t8 = post.accelerometer("t8", 180);
  post.filtered("upper_neck_fx_unfiltered_N", "neck_fx_N", 1000);
  const std::vector<double> neck_fz =
      post.filtered("upper_neck_fz_unfiltered_N", "neck_fz_N", 1000);
  const std::vector<double> neck_my =
      post.filtered("upper_neck_my_unfiltered_Nm", "neck_my_Nm", 600);
  // huston17's lower neck (C7/T1), filtered like the upper neck (SAE J211 neck load cells).
  post.filtered("lower_neck_fx_unfiltered_N", "lower_neck_fx_N", 1000);
  const std::vector<double> lower_neck_fz =
      post.filtered("lower_neck_fz_unfiltered_N", "lower_neck_fz_N", 1000);
  const std::vector<double> lower_neck_my =
      post.filtered("lower_neck_my_unfiltered_Nm", "lower_neck_my_Nm", 600);
  post.filtered("lumbar_fx_unfiltered_N", "lumbar_fx_N", 1000);
  post.filtered("lumbar_fz_unfiltered_N", "lumbar_fz_N", 1000);
  post.filtered("lumbar_my_unfiltered_Nm", "lumbar_my_Nm", 600);
  post.filter_belts();
  const std::vector<double> femur_r = post.filtered("r_femur_fz_unfiltered_N", "r_femur_fz_N", 600);
  const std::vector<double> femur_l = post.filtered("l_femur_fz_unfiltered_N", "l_femur_fz_N", 600);
  // Chest deflection, compression and the thorax's force (the belt's normal load at the
  // sternum) at CFC 180, as the regulations filter chest deflection.
  const std::vector<double> deflection =
      post.filtered("chest_deflection_unfiltered_mm", "chest_deflection_mm", 180);
  const std::vector<double> compression =
      post.filtered("chest_compression_unfiltered", "chest_compression", 180);
  const std::vector<double> chest_force =
      post.filtered("chest_force_unfiltered_N", "chest_force_N", 180);
  // A pendulum impactor's force and the thorax's deflection under its face, at CFC 180 as the
  // chest's (restraints/impactor.h).
  const std::vector<double> impactor_force =
      post.filtered("impactor_force_unfiltered_N", "impactor_force_N", 180);
  const std::vector<double> impactor_deflection =
      post.filtered("impactor_deflection_unfiltered_mm", "impactor_deflection_mm", 180);
  post.commit();

  std::vector<SummaryValue> s;
  if (!head.empty()) {
    s.push_back({"hic15", hic(post.time(), head, 0.015).value});
    s.push_back({"hic36", hic(post.time(), head, 0.036).value});
    s.push_back({"head_peak_g", peak(head)});
    s.push_back({"head_3ms_g", cumulative_exceedance_g(head, T, 0.003)});
  }
  // BrIC from the head's angular velocity about its own (J211) axes at CFC 60, the class NHTSA's
  // THOR procedures give angular rate sensors (not among occsim's sources: check it against the
  // protocol you follow).
  if (const auto w_head = own_angular_velocity_rad_s(post, "head", 60); !w_head[0].empty())
    s.push_back({"bric", bric(w_head[0], w_head[1], w_head[2])});
  if (!chest.empty()) {
    // FMVSS 208's cumulative definition; the continuous one for comparison.
    s.push_back({"chest_3ms_g", cumulative_exceedance_g(chest, T, 0.003)});
    s.push_back({"chest_3ms_continuous_g", continuous_exceedance_g(chest, T, 0.003)});
  }
  if (!t8.empty()) s.push_back({"t8_3ms_g", cumulative_exceedance_g(t8, T, 0.003)});
  if (!pelvis.empty()) s.push_back({"pelvis_peak_g", peak(pelvis)});
  s.push_back({"head_excursion_x_mm", peak(post.column("head_x_m"), 1000)});
  s.push_back({"head_excursion_z_mm", signed_extreme(post.column("head_z_m"), 1000)});
  s.push_back(
      {"knee_excursion_x_mm", max_of(post.column("r_knee_x_m"), post.column("l_knee_x_m"), 1000)});
  s.push_back({"t1_excursion_x_mm", peak(post.column("t1_x_m"), 1000)});
  s.push_back({"pelvis_excursion_x_mm", peak(post.column("h_point_x_m"), 1000)});
  const std::vector<double> torso = forward_rotation_deg(post, "upper_torso");
  if (!torso.empty()) s.push_back({"torso_forward_rotation_peak_deg", peak(torso)});
  s.push_back({"shoulder_belt_upper_peak_kN", peak(post.column("belt_shoulder_upper_N"), 1e-3)});
  s.push_back({"shoulder_belt_lower_peak_kN", peak(post.column("belt_shoulder_lower_N"), 1e-3)});
  s.push_back({"lap_belt_peak_kN", peak(post.column("belt_lap_outboard_N"), 1e-3)});
  s.push_back({"lap_belt_inboard_peak_kN", peak(post.column("belt_lap_inboard_N"), 1e-3)});
  // The peak compression of either femur (FMVSS 208 limits it to 10 kN).
  s.push_back({"femur_force_peak_kN", max_of(femur_r, femur_l, -1e-3)});
  s.push_back({"neck_tension_peak_N", peak(neck_fz)});
  s.push_back({"neck_flexion_moment_peak_Nm", peak(neck_my)});
  if (!neck_fz.empty()) s.push_back({"nij", nij(neck_fz, neck_my, kHybridIII50thMale)});
  if (!lower_neck_fz.empty()) {
    s.push_back({"lower_neck_tension_peak_N", peak(lower_neck_fz)});
    s.push_back({"lower_neck_flexion_moment_peak_Nm", peak(lower_neck_my)});
  }
  // Submarining: a lap belt point above the ASIS (belt_<belt>_<point>_above_asis_mm > 0).
  double above_max = -std::numeric_limits<double>::infinity();
  std::optional<double> submarined_s;
  const std::vector<std::vector<double>> above = columns_ending(c, "_above_asis_mm");
  for (const std::vector<double>& mm : above) {
    for (std::size_t i = 0; i < mm.size(); ++i) {
      above_max = std::max(above_max, mm[i]);
      if (mm[i] > 0 && (!submarined_s || post.time()[i] < *submarined_s))
        submarined_s = post.time()[i];
    }
  }
  if (std::isfinite(above_max)) {
    s.push_back({"lap_belt_above_asis_max_mm", above_max});
    s.push_back({"submarining", submarined_s ? 1.0 : 0.0});
    s.push_back({"submarining_time_ms",
                 submarined_s ? std::optional<double>(1e3 * *submarined_s) : std::nullopt});
  }
  // The lap belt's angle to the pelvis (the smaller of its points') when the outboard lap belt's
  // force falls back to 3 kN after its peak, Haland & Nilson's instant (at the peak if it stays
  // below 3 kN).
  const std::vector<std::vector<double>> angles = columns_ending(c, "_track_angle_deg");
  const std::vector<double> lap = post.column("belt_lap_outboard_N");
  if (!angles.empty() && !lap.empty()) {
    std::size_t at =
        static_cast<std::size_t>(std::max_element(lap.begin(), lap.end()) - lap.begin());
    while (at + 1 < lap.size() && lap[at] > kLapBeltAngleForce_N) ++at;
    double angle = std::numeric_limits<double>::infinity();
    for (const std::vector<double>& deg : angles)
      if (at < deg.size()) angle = std::min(angle, deg[at]);
    if (std::isfinite(angle)) s.push_back({"lap_belt_pelvis_angle_deg", angle});
  }
  if (!impactor_force.empty()) {
    s.push_back({"impactor_force_peak_kN", peak(impactor_force, 1e-3)});
    s.push_back({"impactor_deflection_peak_mm", peak(impactor_deflection)});
  }
  const std::vector<std::vector<double>> abdomen = columns_ending(c, "_abdomen_penetration_mm");
  if (!abdomen.empty()) {
    double most = 0;
    for (const std::vector<double>& mm : abdomen)
      for (double v : mm) most = std::max(most, v);
    s.push_back({"abdomen_penetration_max_mm", most});
  }
  if (!deflection.empty()) {
    std::vector<double> deflection_m(deflection.size());
    for (std::size_t i = 0; i < deflection.size(); ++i) deflection_m[i] = 1e-3 * deflection[i];
    s.push_back({"chest_deflection_max_mm", peak(deflection)});
    s.push_back({"viscous_criterion_max_mps", viscous_criterion_mps(deflection_m, compression, T)});
    s.push_back({"chest_force_max_N", peak(chest_force)});
  }
  return s;
}

}  // namespace occsim::post
