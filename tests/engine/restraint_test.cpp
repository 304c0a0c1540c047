// One-way belt springs and contact characteristics on a single body, against their laws.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/belt.h"
#include "engine/contact.h"
#include "tests/test_support.h"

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

// A sphere (a hand, radius 45 mm) over a plane z = 0 facing up (-z): its centre at
// z = -0.045 + depth.
struct SphereOnPlane {
  body::BodyModel model = test::composite_model("p50");
  Articulation a;
  ContactSurface plane;
  SphereOnPlane() {
    Link hand;
    hand.segment = body::Segment::r_hand;
    hand.mass_kg = 0.5;
    hand.principal_inertia_kg_m2 = Eigen::Vector3d::Constant(4e-4);
    hand.pivot_in_parent_m.setZero();
    hand.pivot_in_child_m.setZero();
    a.links.push_back(hand);
    plane.name = "plane";
    plane.point_W_m.setZero();
    plane.normal_W = Eigen::Vector3d(0, 0, -1);
    plane.u_W = Eigen::Vector3d::UnitX();
    plane.characteristic = {{0, 0.01, 0.02}, {0, 100, 400}, 50000, 0, 0};
  }
  double radius() const {
    return std::get<body::Sphere>(model.segment(body::Segment::r_hand).solid).radius_m;
  }
  // Returns the force the plane exerts on the sphere at this depth and velocity.
  Eigen::Vector3d force(Contacts& c, double depth,
                        const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
    BodyState s = body_at(0, 0);
    s.links[0].p_WScm_m = Eigen::Vector3d(0, 0, -radius() + depth);
    s.links[0].v_WScm_mps = v;
    Loads loads = Loads::zero(1);
    c.add_loads(s, loads);
    return loads.force_W_N[0];
  }
};

TEST_CASE("contact loads along the force-deflection curve and unloads along the steeper line") {
  SphereOnPlane rig;
  Contacts c(rig.model, rig.a, {rig.plane}, 1e-4);
  CHECK(rig.force(c, -0.001).norm() == 0);
  // Loading: the curve, pushing the sphere up (-z).
  CHECK(rig.force(c, 0.005).z() == doctest::Approx(-50));
  CHECK(rig.force(c, 0.015).z() == doctest::Approx(-250));
  // Unloading from 15 mm at 50 kN/m: 250 - 50000 * 0.002 = 150 N at 13 mm (loading gives 190).
  CHECK(rig.force(c, 0.013).z() == doctest::Approx(-150));
  // Reloading climbs the same line back to the curve.
  CHECK(rig.force(c, 0.015).z() == doctest::Approx(-250));
  // Unloaded past the line's zero (10 mm) the surface no longer pushes.
  CHECK(rig.force(c, 0.0095).norm() == 0);
}

TEST_CASE("contact damping resists penetration and friction opposes sliding, never pulling") {
  SphereOnPlane rig;
  rig.plane.characteristic.damping_Ns_per_m = 100;
  rig.plane.characteristic.friction_coefficient = 0.5;
  Contacts c(rig.model, rig.a, {rig.plane}, 1e-4);
  // Moving into the plane at 1 m/s adds 100 N; sliding along +x at 1 m/s meets mu * N.
  const Eigen::Vector3d f = rig.force(c, 0.005, {1, 0, 1});
  CHECK(f.z() == doctest::Approx(-150));
  // Friction is smoothed below v_s = 4 mu N dt / m = 0.06 m/s (its stability bound): at 1 m/s
  // it is mu N / sqrt(1 + v_s^2).
  const double v_s = 4 * 0.5 * 150 * 1e-4 / 0.5;
  CHECK(f.x() == doctest::Approx(-0.5 * 150 / std::sqrt(1 + v_s * v_s)));
  // Leaving fast: damping would pull, the force is clamped at zero.
  CHECK(rig.force(c, 0.004, {0, 0, -5}).norm() == 0);
}

TEST_CASE("a bounded surface ends at its edges and a segment behind it feels nothing") {
  SphereOnPlane rig;
  rig.plane.half_size_m = Eigen::Vector2d(0.1, 0.1);
  rig.plane.point_W_m = Eigen::Vector3d(0.3, 0, 0);  // the sphere is outside the rectangle
  Contacts outside(rig.model, rig.a, {rig.plane}, 1e-4);
  CHECK(rig.force(outside, 0.005).norm() == 0);
  rig.plane.point_W_m.setZero();
  rig.plane.half_size_m.setZero();
  rig.plane.thickness_m = 0.05;
  Contacts thin(rig.model, rig.a, {rig.plane}, 1e-4);
  CHECK(rig.force(thin, 0.06).norm() == 0);
}

}  // namespace
}  // namespace occsim::engine
