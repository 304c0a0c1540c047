// Huston's walking (section 15.4, figures 15.12-15.14) as the shipped scene runs it: what the
// seed shows (foot, knee and hip forces of about a body weight and more, the foot's two stance
// peaks and the valley between them), the normal gait's figures (Winter 2009; the project's
// notes), and the laws the run must keep: the floor carries the weight on average, Newton on the
// leg below each joint, and the engine's dynamics agreeing with the plan.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "tests/scene_runner.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

constexpr double kG = 9.80665;

const test::SceneRun& walk() {
  static const test::SceneRun run = test::run_scene_file("scenes/walking.toml");
  return run;
}

std::vector<double> column(const char* name) { return walk().result.channels.column_values(name); }

// The samples of the reported stride, the third (2.2-3.3 s).
bool in_last_stride(double t_s) { return t_s >= 2.2 - 1e-9; }

TEST_CASE(
    "walking: the foot force has two stance peaks of 1.1-1.3 body weights, a valley between") {
  REQUIRE(walk().result.complete);
  const std::map<std::string, double>& s = walk().summary;
  // The note and Huston's figure 15.12: peaks of 1.1-1.3 body weights, the valley near 0.7-0.8.
  CHECK(s.at("foot_vertical_peak_bw") >= 1.1);
  CHECK(s.at("foot_vertical_peak_bw") <= 1.3);
  CHECK(s.at("foot_vertical_valley_bw") < 0.9);
  CHECK(s.at("foot_vertical_valley_bw") > 0.6);
  // Knee and hip carry less than the foot by the leg below them (figures 15.13-15.14: up to
  // about 1.2 and 1.1 body weights).
  CHECK(s.at("knee_vertical_peak_bw") < s.at("foot_vertical_peak_bw"));
  CHECK(s.at("hip_vertical_peak_bw") < s.at("knee_vertical_peak_bw"));
  CHECK(s.at("hip_vertical_peak_bw") > 0.9);
}

TEST_CASE("walking: a normal adult's stride and speed") {
  // Normal adult walking: stride about 1.4 m at about 1.3 m/s (the note; Winter 2009). The
  // model's legs and the fitted angles give their own, within 20 %: its pelvis neither turns
  // nor tilts, which would lengthen each step (Saunders, Inman and Eberhart's determinants of
  // gait, 1953), and between subjects stride and speed spread by about 10 % (one SD).
  const std::map<std::string, double>& s = walk().summary;
  CHECK(s.at("stride_length_m") > 0.8 * 1.4);
  CHECK(s.at("stride_length_m") < 1.2 * 1.4);
  CHECK(s.at("walking_speed_mps") > 0.8 * 1.3);
  CHECK(s.at("walking_speed_mps") < 1.2 * 1.3);
}

TEST_CASE("walking: over the stride the floor carries the body's weight on average") {
  // Steady walking: the body's vertical momentum is the same at both ends of the stride.
  const std::vector<double> t = column("time_s");
  const std::vector<double> r = column("r_foot_vertical_bw"), l = column("l_foot_vertical_bw");
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    if (in_last_stride(t[i])) {
      sum += r[i] + l[i];
      ++n;
    }
  // The rectangle rule over 1100 samples of a smooth curve: 0.2 %.
  CHECK(sum / n == doctest::Approx(1.0).epsilon(2e-3));
}

TEST_CASE("walking: each joint carries the floor's force less the leg below it, Newton's way") {
  // The knee's and the hip's vertical forces (from the engine's Newton-Euler joint loads) against
  // the foot's (the walker's applied force) and the recorded accelerations of what lies below:
  // F_joint = F_floor + sum m_k (a_k,z - g) / W in body weights (W z down).
  const std::vector<double> t = column("time_s");
  const std::vector<double> foot = column("r_foot_vertical_bw");
  const std::vector<double> knee = column("r_knee_vertical_bw");
  const std::vector<double> hip = column("r_hip_vertical_bw");
  REQUIRE(!knee.empty());
  REQUIRE(!hip.empty());
  const std::vector<double> a_foot = column("r_foot_az_mps2"), a_shank = column("r_shank_az_mps2"),
                            a_thigh = column("r_thigh_az_mps2");
  REQUIRE(!a_thigh.empty());
  // m50's segment masses over the body's (huston17 m50: body/huston_tables).
  const body::BodyModel model = test::huston_model("m50");
  const double M = model.mass_kg;
  const double m_foot = model.segment(body::Segment::r_foot).mass_kg / M;
  const double m_shank = model.segment(body::Segment::r_shank).mass_kg / M;
  const double m_thigh = model.segment(body::Segment::r_thigh).mass_kg / M;
  double worst_knee = 0, worst_hip = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!in_last_stride(t[i])) continue;
    const double below_knee =
        foot[i] + m_foot * (a_foot[i] - kG) / kG + m_shank * (a_shank[i] - kG) / kG;
    const double below_hip = below_knee + m_thigh * (a_thigh[i] - kG) / kG;
    worst_knee = std::max(worst_knee, std::abs(knee[i] - below_knee));
    worst_hip = std::max(worst_hip, std::abs(hip[i] - below_hip));
  }
  // The recorded forces are the step's, the accelerations the step's too: exact but for the
  // walker's force being taken at the step's start, 1e-3 body weights.
  CHECK(worst_knee < 1e-3);
  CHECK(worst_hip < 1e-3);
}

TEST_CASE("walking: the engine's dynamics agree with the plan (the lower torso's hold is idle)") {
  // The hold carries the plan's residual: the vertical part within 5 % of the weight (measured:
  // 3.9 %, where it also carries the pitch the soles cannot give after a heel strike: the
  // servos' tracking under it), its position error below a millimetre.
  CHECK(walk().summary.at("pelvis_hold_peak_bw") < 0.05);
  const std::vector<double> t = column("time_s"), e = column("pelvis_hold_error_mm");
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > 0) worst = std::max(worst, e[i]);
  CHECK(worst < 1.0);
}

TEST_CASE("walking: the body sways over its stance foot and keeps its balance sideways") {
  // The linear inverted pendulum's sway (engine/walk_plan.h) moves the lower torso a few
  // centimetres toward each stance foot, as a walker's centre of mass does (about 4 cm peak to
  // peak at this speed; Orendurff et al., J Rehabil Res Dev 41, 2004). With it the hips carry
  // the frontal-plane balance, and what is left for the upright hold is the pendulum's
  // approximation (the legs' and arms' own motion): without sway it is the whole balance, 84 N m.
  const std::vector<double> t = column("time_s"), y = column("lower_torso_y_m");
  const std::vector<double> roll = column("pelvis_hold_roll_Nm");
  const std::vector<double> hip = column("r_hip_Mx_Nm");
  double y_min = 1, y_max = -1, roll_peak = 0, hip_peak = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!in_last_stride(t[i])) continue;
    y_min = std::min(y_min, y[i]);
    y_max = std::max(y_max, y[i]);
    roll_peak = std::max(roll_peak, std::abs(roll[i]));
    hip_peak = std::max(hip_peak, std::abs(hip[i]));
  }
  CHECK(y_max - y_min > 0.03);
  CHECK(y_max - y_min < 0.06);
  CHECK(roll_peak < 40);
  // The hip's abduction moment in stance: about 0.6-0.9 N m per kg of body mass (Winter 2009).
  const double mass_kg = test::huston_model("m50").mass_kg;
  CHECK(hip_peak / mass_kg > 0.4);
  CHECK(hip_peak / mass_kg < 1.0);
}

TEST_CASE("walking: a faster cadence raises the stance peaks and deepens the valley") {
  // Measured gait: the vertical force's peaks rise and its valley falls with walking speed
  // (Keller et al., Clin Biomech 11, 1996; Winter 2009), the stride length here being the
  // legs' own (the same angles), so speed goes with cadence.
  const test::SceneRun fast = test::run_scene_file("scenes/walking.toml", {"gait.stride_s=1.0"});
  const test::SceneRun slow = test::run_scene_file("scenes/walking.toml", {"gait.stride_s=1.2"});
  REQUIRE(fast.result.complete);
  REQUIRE(slow.result.complete);
  const std::map<std::string, double>& normal = walk().summary;
  CHECK(fast.summary.at("walking_speed_mps") > normal.at("walking_speed_mps"));
  CHECK(slow.summary.at("walking_speed_mps") < normal.at("walking_speed_mps"));
  CHECK(fast.summary.at("foot_vertical_peak_bw") > normal.at("foot_vertical_peak_bw"));
  CHECK(slow.summary.at("foot_vertical_peak_bw") < normal.at("foot_vertical_peak_bw"));
  CHECK(fast.summary.at("foot_vertical_valley_bw") < normal.at("foot_vertical_valley_bw"));
  CHECK(slow.summary.at("foot_vertical_valley_bw") > normal.at("foot_vertical_valley_bw"));
  // The same angles, the same stride length: to the sampling of the stride's ends (1 mm).
  CHECK(std::abs(fast.summary.at("stride_length_m") - normal.at("stride_length_m")) < 1e-3);
}

}  // namespace
}  // namespace occsim
