// Soft tissue under the belt against its law: hysteresis, rate dependence, the PMHS calibration,
// the sternum point's balance of belt push and thorax resistance, and a lap belt sinking into
// the abdomen only above the ASIS.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "restraints/belt.h"
#include "restraints/soft_tissue.h"

namespace occsim::restraints {
namespace {

TEST_CASE("unloading along the steeper line dissipates 1 - 1/r of a linear loading's work") {
  SoftTissueSpec spec;
  spec.deflection_m = {0.05};
  spec.force_N = {2000};
  spec.unloading_ratio = 3;
  spec.damping_Ns_per_m = 0;
  SoftTissue chest(spec);
  double loading_J = 0, unloading_J = 0;
  const int n = 5000;
  for (int i = 1; i <= n; ++i) {  // to 50 mm and back, by the trapezoid rule
    const double d0 = 0.05 * (i - 1) / n, d1 = 0.05 * i / n;
    loading_J += 0.5 * (chest.force_N(d0, 0) + chest.force_N(d1, 0)) * (d1 - d0);
    chest.accept(d1, 0);
  }
  for (int i = n - 1; i >= 0; --i) {
    const double d0 = 0.05 * (i + 1) / n, d1 = 0.05 * i / n;
    unloading_J += 0.5 * (chest.force_N(d0, 0) + chest.force_N(d1, 0)) * (d0 - d1);
    chest.accept(d1, 0);
  }
  CHECK(loading_J == doctest::Approx(0.5 * 2000 * 0.05).epsilon(1e-6));
  // The trapezoid rule is exact on the straight pieces: only the kink at the zero crossing
  // costs, less than one 10 um step of 2 kN.
  CHECK(1 - unloading_J / loading_J == doctest::Approx(2.0 / 3).epsilon(1e-3));
}

TEST_CASE(
    "lifted off, the tissue comes back along its unloading line against its damping to the set") {
  SoftTissue chest(chest_tissue());
  chest.accept(0.03, 0);  // pressed 30 mm in
  CHECK(chest.surface_deflection_m() == 0.03);
  // Unloaded along the line of slope k_u = r K(d_max) / d_max, the force reaches zero at the set,
  // d_max (1 - 1 / r): 20 mm for r = 3.
  const double r = chest_tissue().unloading_ratio;
  const double set_m = 0.03 * (1 - 1 / r);
  CHECK(chest.force_N(set_m, 0) == doctest::Approx(0).scale(1));
  CHECK(chest.force_N(set_m + 1e-4, 0) > 0);
  // The belt's point goes on out to the undeformed surface, pressing nothing (its own deflection
  // 0). The tissue follows c ds/dt = -k_u (s - set): after t, s = set + (d_max - set) e^(-t / T),
  // T = c / k_u (K(30 mm) = 1150 N: k_u = 115 kN/m, T = 2.6 ms), step by step exactly.
  const double k_u = r * 1150 / 0.03;
  const double T = chest_tissue().damping_Ns_per_m / k_u;
  const double dt = 1e-4;
  for (int i = 1; i <= 30; ++i) {
    chest.accept(0, dt);
    CHECK(chest.deflection_m() == 0);
    CHECK(chest.surface_deflection_m() ==
          doctest::Approx(set_m + (0.03 - set_m) * std::exp(-i * dt / T)).epsilon(1e-9));
  }
  // After 40 time constants it rests at the set, and a load pressing again meets nothing above it.
  for (int i = 0; i < 1000; ++i) chest.accept(0, dt);
  CHECK(chest.surface_deflection_m() == doctest::Approx(set_m).epsilon(1e-12));
  CHECK(chest.force_N(set_m - 1e-3, 0) == 0);
  // Pressed beyond it again, the tissue's deflection is the load's.
  chest.accept(0.025, dt);
  CHECK(chest.surface_deflection_m() == 0.025);
  // Without damping nothing holds it back: it is at the set at once.
  SoftTissueSpec undamped = chest_tissue();
  undamped.damping_Ns_per_m = 0;
  SoftTissue quick(undamped);
  quick.accept(0.03, 0);
  quick.accept(0, dt);
  CHECK(quick.surface_deflection_m() == doctest::Approx(set_m));
}

TEST_CASE("the thorax's resistance grows with the rate of deflection") {
  SoftTissue chest(chest_tissue());
  chest.accept(0.01, 0);
  const double c = chest_tissue().damping_Ns_per_m;
  // 1 mm in 0.1 ms is 10 m/s: c times 10 m/s above the quasi-static force.
  CHECK(chest.force_N(0.011, 1e-4) - chest.force_N(0.011, 0) == doctest::Approx(c * 10));
}

TEST_CASE("the tissue reports the force it balanced at its accepted deflection, rate included") {
  SoftTissue chest(chest_tissue());
  chest.accept(0.01, 0);
  const double f = chest.force_N(0.011, 1e-4);
  chest.accept(0.011, 1e-4);
  CHECK(chest.last_force_N() == f);
}

TEST_CASE("the default chest meets the PMHS diagonal-belt band of Kent et al. 2004") {
  // 0.7-2.4 kN at 19-58 mm (the note's crash-reference.md): a quasi-static secant between
  // 35 and 43 N/mm across it (0.7 kN / 19 mm = 37 N/mm, 2.4 kN / 58 mm = 41 N/mm, widened by
  // 5 % for the band's spread).
  const SoftTissue chest(chest_tissue());
  for (double d : {0.019, 0.03, 0.04, 0.05, 0.058}) {
    CAPTURE(d);
    const double secant_N_per_mm = chest.force_N(d, 0) / (1e3 * d);
    CHECK(secant_N_per_mm > 35);
    CHECK(secant_N_per_mm < 43);
  }
}

TEST_CASE("the sternum point sinks until the belt's push balances the thorax") {
  // A belt from an anchor behind and to the left over a chest point at the body's centre to an
  // anchor behind and to the right; the body moves forward (+x) into it.
  BeltSpec b;
  b.name = "chest";
  BeltPoint sternum{0, {0, 0, 0}, "chest_left"};
  sternum.chest = true;
  b.points = {{-1, {-0.3, -0.5, 0}, "anchor"}, sternum, {-1, {-0.3, 0.5, 0}, "anchor"}};
  b.span_names = {"left", "right"};
  b.material = {{1.0}, {1e5}};
  b.damping_Ns_per_m = 0;
  SoftTissueSpec spec = chest_tissue();
  spec.damping_Ns_per_m = 0;
  spec.depth_m = 0.2;
  Belts belts({b}, nullptr, spec, abdomen_tissue());
  engine::Loads loads = engine::Loads::zero(1);
  auto at = [](double x, double t) {
    engine::BodyState s;
    s.time_s = t;
    s.links.push_back({Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 0, 0),
                       Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
    s.joints.resize(1);
    return s;
  };
  belts.add_loads(at(0, 0), loads);
  loads.clear();
  belts.add_loads(at(0.05, 1e-4), loads);
  const double d = belts.deflection_m(0, 1);
  CHECK(d > 0.001);
  CHECK(d < 0.05);  // the belt stretches too
  // The body feels the belt's push, which the thorax holds: F = K(d).
  const SoftTissue law(spec);
  CHECK(-loads.force_W_N[0].x() == doctest::Approx(law.force_N(d, 0)).epsilon(1e-5));
  // And the spans' tension is the webbing's at the sunk point's geometry.
  const double l = std::hypot(0.3 + 0.05 - d, 0.5);
  const double l0 = std::hypot(0.3, 0.5);
  CHECK(belts.tension_N(0, 0) == doctest::Approx(1e5 * (l / l0 - 1)).epsilon(1e-5));
}

// One body link at the origin moving forward (+x) by x into a lap belt from two anchors behind
// it, over two points on a track along -z (up the pelvis) whose mark (the ASIS) lies `below_m`
// above the points' start (negative: the points start above it).
struct LapBelt {
  Belts belts;
  engine::Loads loads = engine::Loads::zero(1);
  explicit LapBelt(double mark_m)
      : belts({lap(mark_m)}, nullptr, SoftTissueSpec{false}, undamped(abdomen_tissue())) {}
  static SoftTissueSpec undamped(SoftTissueSpec t) {
    t.damping_Ns_per_m = 0;
    t.depth_m = 0.2;
    return t;
  }
  static BeltSpec lap(double mark_m) {
    BeltSpec b;
    b.name = "lap";
    BeltPoint right{0, {0, 0.1, 0}, "pelvis_right"}, left{0, {0, -0.1, 0}, "pelvis_left"};
    for (BeltPoint* p : {&right, &left}) {
      p->slides = true;  // frictionless: the spans' tensions are equal and the capstan's normal
                         // load, mean tension times turn, is the spans' net pull on the point
      p->tracked = true;
      p->track_end_m = p->p_m + Eigen::Vector3d(0, 0, -0.1);
      p->track_friction = 10;  // holds the points on the track where they start
      p->mark_m = mark_m;
      p->mark = "asis";
      p->abdomen = true;
    }
    b.points = {{-1, {-0.3, 0.5, 0}, "anchor"}, right, left, {-1, {-0.3, -0.5, 0}, "anchor"}};
    b.span_names = {"outboard", "front", "inboard"};
    b.material = {{1.0}, {1e5}};
    b.damping_Ns_per_m = 0;
    return b;
  }
  // Steps to t at x and returns the force (N, W) on the body.
  Eigen::Vector3d step(double x, double t) {
    engine::BodyState s;
    s.time_s = t;
    s.links.push_back({Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 0, 0),
                       Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
    s.joints.resize(1);
    loads.clear();
    belts.add_loads(s, loads);
    return loads.force_W_N[0];
  }
};

TEST_CASE("a lap belt above the ASIS sinks into the abdomen until its push balances it") {
  LapBelt lap(-0.05);  // the points start 50 mm above the ASIS: past the pelvis's band
  lap.step(0, 0);
  const Eigen::Vector3d f_W = lap.step(0.05, 1e-4);
  const double right = lap.belts.deflection_m(0, 1), left = lap.belts.deflection_m(0, 2);
  MESSAGE("abdomen penetration " << 1e3 * right << " mm at " << -f_W.x() << " N");
  CHECK(right > 0.005);
  // Both points balanced by the sweeps (1e-9 m) in a symmetric belt: equal to far below that.
  CHECK(right == doctest::Approx(left).epsilon(1e-6));
  // The front span joins two points of one body: the body feels the two outer spans' pulls,
  // which the two points' tissue holds, F = 2 K(d) (the roots close to 1e-9 m of d).
  const SoftTissue law(LapBelt::undamped(abdomen_tissue()));
  CHECK(-f_W.x() == doctest::Approx(2 * law.force_N(right, 0)).epsilon(1e-5));
}

TEST_CASE("a lap belt below the ASIS bears on the pelvis and does not sink") {
  LapBelt lap(0.05);  // the ASIS 50 mm above the points
  lap.step(0, 0);
  const Eigen::Vector3d f_W = lap.step(0.05, 1e-4);
  CHECK(lap.belts.deflection_m(0, 1) == 0);
  CHECK(lap.belts.deflection_m(0, 2) == 0);
  // The rigid geometry's tension: the webbing through its frictionless points stretched from its
  // length at x = 0 (two outer spans and the 0.2 m front span) to its length at x = 0.05.
  const double l = std::hypot(0.35, 0.4), l0 = std::hypot(0.3, 0.4);
  const double strain = (2 * l + 0.2) / (2 * l0 + 0.2) - 1;
  CHECK(lap.belts.tension_N(0, 0) == doctest::Approx(1e5 * strain).epsilon(1e-6));
  CHECK(-f_W.x() > 0);
}

TEST_CASE("the lap belt's angle to the pelvis is the belt's line against the track") {
  // Anchors behind and below the points (+z down here), the track up (-z): the belt's line at a
  // point, the sum of its spans' directions, points back and down at 45 degrees in the x-z
  // plane, 135 degrees from the track.
  BeltSpec b = LapBelt::lap(0.05);
  b.points.front().p_m = {-0.3, 0.5, 0.3};
  b.points.back().p_m = {-0.3, -0.5, 0.3};
  Belts belts({b}, nullptr, SoftTissueSpec{false}, SoftTissueSpec{false});
  engine::Loads loads = engine::Loads::zero(1);
  engine::BodyState s;
  s.links.push_back({Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                     Eigen::Vector3d::Zero()});
  s.joints.resize(1);
  belts.add_loads(s, loads);
  std::vector<double> values;
  belts.channel_values(values);
  const std::vector<std::string> names = belts.channel_names();
  const auto value = [&](const std::string& n) {
    const auto it = std::find(names.begin(), names.end(), n);
    REQUIRE(it != names.end());
    return values[static_cast<std::size_t>(it - names.begin())];
  };
  // The belt's line at pelvis_right: (-0.3, 0.4, 0.3)/|.| + (0, -1, 0), so x-z (-0.3, 0.3) over
  // the same length: 45 degrees down and back, to rounding.
  CHECK(value("belt_lap_pelvis_right_track_angle_deg") == doctest::Approx(135).epsilon(1e-12));
  CHECK(value("belt_lap_pelvis_left_track_angle_deg") == doctest::Approx(135).epsilon(1e-12));
}

}  // namespace
}  // namespace occsim::restraints
