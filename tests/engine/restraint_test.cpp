// One-way belt springs on a single body, against their law.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/belt.h"

namespace occsim::engine {
namespace {

// A state with one link (the lower torso) at x metres along W's x axis, at rest.
BodyState body_at(double x, double t) {
  BodyState s;
  s.time_s = t;
  s.links.push_back({Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 0, 0), Eigen::Vector3d::Zero(),
                     Eigen::Vector3d::Zero()});
  s.joints.resize(1);
  return s;
}

// A belt from an anchor at the origin through a point on the body to an anchor at x = 2 m; the
// first span is the retractor's. Snugged with the body at x = 1.
BeltSpec straight_belt() {
  BeltSpec b;
  b.name = "test";
  b.points = {{-1, {0, 0, 0}}, {0, {0, 0, 0}}, {-1, {2, 0, 0}}};
  b.span_names = {"retractor", "buckle"};
  b.stiffness_N_per_strain = 1e5;
  b.damping_Ns_per_m = 0;
  b.slack_m = 0.05;
  return b;
}

double tension(Belts& belts, double x, double t, std::size_t span) {
  Loads loads = Loads::zero(1);
  belts.add_loads(body_at(x, t), loads);
  return belts.tension_N(0, span);
}

TEST_CASE("a belt is slack until its slack is taken up, then pulls as EA times strain") {
  Belts belts({straight_belt()});
  CHECK(tension(belts, 1.0, 0.0, 0) == 0);     // snug at t = 0, plus 50 mm of slack
  CHECK(tension(belts, 1.04, 0.001, 0) == 0);  // 40 mm: still slack
  // 100 mm out: span 0 is 1.1 m long over a free length of 1.05 m.
  CHECK(tension(belts, 1.1, 0.002, 0) == doctest::Approx(1e5 * 0.05 / 1.05));
}

TEST_CASE("a belt never pushes: a shortened span carries no force") {
  Belts belts({straight_belt()});
  tension(belts, 1.0, 0.0, 0);
  for (double x : {1.1, 1.3, 0.7, 1.0}) {
    CAPTURE(x);
    // The span on the far side shortens whenever the body moves toward its anchor.
    CHECK(tension(belts, x, 0.001, 1) >= 0);
    CHECK(tension(belts, x, 0.001, 0) >= 0);
  }
  CHECK(tension(belts, 1.2, 0.002, 1) == 0);
}

TEST_CASE("a belt's force acts on the body along the webbing, toward the anchor") {
  Belts belts({straight_belt()});
  tension(belts, 1.0, 0.0, 0);
  Loads loads = Loads::zero(1);
  belts.add_loads(body_at(1.2, 0.001), loads);
  CHECK(loads.force_W_N[0].x() == doctest::Approx(-belts.tension_N(0, 0)));
  CHECK(loads.torque_W_Nm[0].norm() == 0);  // the point is at the centre of mass
}

TEST_CASE("a load limiter caps the retractor span and keeps the webbing it paid out") {
  BeltSpec spec = straight_belt();
  spec.load_limiter = {true, 4000};
  Belts belts({spec});
  tension(belts, 1.0, 0.0, 0);
  double peak = 0;
  for (double x = 1.0; x <= 1.3; x += 0.001) peak = std::max(peak, tension(belts, x, 0.001, 0));
  CHECK(peak == doctest::Approx(4000));
  CHECK(peak <= 4000);
  // Back to 1.2 m: the paid-out webbing (free length now 1.3 / 1.04 = 1.25 m) leaves it slack.
  CHECK(tension(belts, 1.2, 0.002, 0) == 0);
}

TEST_CASE("an unlocked retractor pays webbing out freely, then holds once it locks") {
  BeltSpec spec = straight_belt();
  spec.slack_m = 0;
  spec.lock_s = 0.01;
  Belts belts({spec});
  CHECK(tension(belts, 1.0, 0.0, 0) == 0);
  CHECK(tension(belts, 1.1, 0.005, 0) == 0);  // reeled out 100 mm before locking
  // Locked at 1.1 m of webbing: 20 mm more stretches it by 0.02 / 1.1.
  CHECK(tension(belts, 1.12, 0.011, 0) == doctest::Approx(1e5 * 0.02 / 1.1));
}

TEST_CASE("a pretensioner pulls webbing in after it fires, up to its force cap") {
  BeltSpec spec = straight_belt();
  spec.slack_m = 0;
  spec.pretensioner = {true, 0.001, 0.08, 0.008, 2000};
  Belts belts({spec});
  CHECK(tension(belts, 1.0, 0.0, 0) == 0);
  CHECK(tension(belts, 1.0, 0.0009, 0) == 0);  // before firing
  // 1 ms after firing it has pulled in 10 mm: EA * 0.01 / 0.99 = 1010 N, below the cap.
  CHECK(tension(belts, 1.0, 0.002, 0) == doctest::Approx(1e5 * 0.01 / 0.99).epsilon(1e-9));
  // Fully fired it would make 8.7 kN; it stops at the cap.
  CHECK(tension(belts, 1.0, 0.02, 0) == doctest::Approx(2000).epsilon(1e-9));
}

}  // namespace
}  // namespace occsim::engine
