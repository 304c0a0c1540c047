// Huston's waitron (section 15.9): the posture found carries the tray with the least load
// sharing, and the simulated body, held in it, carries the moments the statics give.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "body/tray_posture.h"
#include "scenes/occupant_model.h"
#include "scenes/tray.h"
#include "tests/scene_runner.h"

namespace occsim {
namespace {

constexpr double kDeg = M_PI / 180;

struct Waiter {
  scenes::Scene scene;
  body::BodyModel model;
  body::TrayPosture best;
};

const Waiter& waiter() {
  static const Waiter w = [] {
    Waiter x;
    x.scene =
        scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/scenes/waiter_tray.toml", {});
    x.model = scenes::occupant_model(x.scene.occupant, x.scene.file);
    x.best = *scenes::scene_tray_posture(x.scene, x.model);
    return x;
  }();
  return w;
}

TEST_CASE("waiter: the posture found beats every perturbed posture that holds the tray as high") {
  const Waiter& w = waiter();
  // The scene's own problem (scenes/tray.h): the arm without the tray, ranges, strengths.
  const scenes::TrayProblem problem = *scenes::scene_tray_problem(w.scene, w.model);
  const body::TrayArm& arm = problem.arm;
  const body::ArmLimits& limits = problem.limits;
  const auto& l = arm.length_m;
  const double height_m = problem.height_m;
  // The posture found holds the tray at that height (1e-9 m: the asin's round-off).
  CHECK(std::abs(l[0] * std::sin(w.best.theta_rad[0]) + l[1] * std::sin(w.best.theta_rad[1]) +
                 l[2] * std::sin(w.best.theta_rad[2]) - height_m) < 1e-9);
  int tried = 0;
  for (double d1 : {-10.0, -5.0, -2.0, -0.5, 0.0, 0.5, 2.0, 5.0, 10.0})
    for (double d2 : {-10.0, -5.0, -2.0, -0.5, 0.0, 0.5, 2.0, 5.0, 10.0}) {
      if (d1 == 0 && d2 == 0) continue;
      const double t1 = w.best.theta_rad[0] + d1 * kDeg, t2 = w.best.theta_rad[1] + d2 * kDeg;
      const double s = (height_m - l[0] * std::sin(t1) - l[1] * std::sin(t2)) / l[2];
      if (std::abs(s) > 1) continue;
      for (double t3 : {std::asin(s), M_PI - std::asin(s)}) {
        const body::TrayPosture p =
            body::tray_posture_at(arm, limits, problem.load_kg, problem.gravity_mps2, {t1, t2, t3});
        bool inside = true;
        for (int i = 0; i < 3; ++i)
          inside = inside && p.flexion_rad[i] >= limits.min_flexion_rad[i] &&
                   p.flexion_rad[i] <= limits.max_flexion_rad[i];
        const double reach_m = l[0] * std::cos(t1) + l[1] * std::cos(t2) + l[2] * std::cos(t3);
        if (!inside || reach_m < problem.reach_m) continue;
        ++tried;
        CHECK(p.stress_ratio >= w.best.stress_ratio - 1e-12);
      }
    }
  CHECK(tried >= 20);
}

TEST_CASE("waiter: the tray is at eye height, as close to the face as a tray fits") {
  // Lighter moments want the hand close to the shoulder: the optimum lies on the reach limit,
  // where the shoulder carries the largest share (14.2 N m, 0.20 of its strength here).
  const Waiter& w = waiter();
  const body::TrayArm arm = body::right_arm(w.model);
  const auto& l = arm.length_m;
  const auto& t = w.best.theta_rad;
  const double reach_m = l[0] * std::cos(t[0]) + l[1] * std::cos(t[1]) + l[2] * std::cos(t[2]);
  CHECK(reach_m == doctest::Approx(scenes::kTrayReach_m).epsilon(1e-3));
  CHECK(std::abs(w.best.moment_Nm[0]) / w.scene.occupant.arm_strength_Nm[0] ==
        doctest::Approx(w.best.stress_ratio).epsilon(1e-12));
}

TEST_CASE("waiter: held in that posture, the body carries the static moments at eye height") {
  const Waiter& w = waiter();
  const test::SceneRun run = test::run_scene_file("scenes/waiter_tray.toml");
  REQUIRE(run.result.complete);
  const Channels& c = run.result.channels;
  const std::size_t n = c.rows();
  // The last 100 ms, after the servos have taken up the load.
  const auto mean_abs = [&](const char* name) {
    const std::vector<double> x = c.column_values(name);
    double sum = 0;
    for (std::size_t i = n - 100; i < n; ++i) sum += std::abs(x[i]);
    return sum / 100;
  };
  // Newton-Euler on the simulated arm against the planar statics: 2 % (the servos hold the
  // posture to a fraction of a degree; the hand's sphere is where the statics put it).
  CHECK(mean_abs("r_shoulder_My_Nm") ==
        doctest::Approx(std::abs(w.best.moment_Nm[0])).epsilon(0.02));
  CHECK(mean_abs("r_elbow_My_Nm") == doctest::Approx(std::abs(w.best.moment_Nm[1])).epsilon(0.02));
  CHECK(mean_abs("r_wrist_My_Nm") == doctest::Approx(std::abs(w.best.moment_Nm[2])).epsilon(0.02));
  // The tray (the hand's centre of mass) at eye level above the soles where the run starts,
  // W z down: 1 mm.
  const std::unique_ptr<scenes::Assembly> a = scenes::assemble(w.scene);
  const engine::BodyState posed = engine::posed_state(a->articulation, a->pose);
  const double heel_m =
      std::get<body::Frustum>(w.model.segment(body::Segment::r_foot).solid).proximal_radius_m;
  const double soles_z =
      posed.links[a->articulation.link_of(body::Segment::r_foot)].p_WScm_m.z() + heel_m;
  const double tray_z = posed.links[a->articulation.link_of(body::Segment::r_hand)].p_WScm_m.z();
  CHECK(soles_z - tray_z ==
        doctest::Approx(scenes::kEyeHeightPerStature * w.model.anthropometry.stature_m)
            .epsilon(1e-3));
}

}  // namespace
}  // namespace occsim
