// Belts of one sliding webbing on a single body, against their laws: the force-strain law, the
// capstan law at a ring, conservation of webbing, and the retractor's lock, film spool,
// pretensioner and load limiter.
#include <doctest/doctest.h>

#include <cmath>

#include "restraints/belt.h"

namespace occsim::restraints {
namespace {

// A state with one link (the lower torso) at p (m) in W, at rest.
engine::BodyState body_at(const Eigen::Vector3d& p, double t) {
  engine::BodyState s;
  s.time_s = t;
  s.links.push_back(
      {Eigen::Matrix3d::Identity(), p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  s.joints.resize(1);
  return s;
}

engine::BodyState body_at(double x, double t) { return body_at({x, 0, 0}, t); }

// Linear webbing of EA = 1e5 N per unit strain.
WebbingMaterial linear_webbing() { return {{1.0}, {1e5}}; }

SoftTissueSpec no_tissue() {
  SoftTissueSpec t;
  t.enabled = false;
  return t;
}

// A belt from a retractor at the origin, locked from t = 0, through a point tied on the body to
// an anchor at x = 2 m. Snugged with the body at x = 1.
BeltSpec straight_belt() {
  BeltSpec b;
  b.name = "test";
  b.points = {{-1, {0, 0, 0}, "retractor"}, {0, {0, 0, 0}, "body"}, {-1, {2, 0, 0}, "anchor"}};
  b.span_names = {"retractor", "buckle"};
  b.material = linear_webbing();
  b.damping_Ns_per_m = 0;
  b.slack_m = 0.05;
  b.retractor.enabled = true;
  return b;
}

double tension(Belts& belts, double x, double t, std::size_t span) {
  engine::Loads loads = engine::Loads::zero(1);
  belts.add_loads(body_at(x, t), loads);
  return belts.tension_N(0, span);
}

TEST_CASE("a belt is slack until its slack is taken up, then pulls by the force-strain law") {
  Belts belts({straight_belt()}, nullptr, no_tissue(), no_tissue());
  CHECK(tension(belts, 1.0, 0.0, 0) == 0);     // snug at t = 0, plus 50 mm of slack
  CHECK(tension(belts, 1.04, 0.001, 0) == 0);  // 40 mm: still slack
  // 100 mm out: span 0 is 1.1 m long over a free length of 1.05 m.
  CHECK(tension(belts, 1.1, 0.002, 0) == doctest::Approx(1e5 * 0.05 / 1.05));
}

TEST_CASE("webbing stretches by its force-strain table, about 10 % at 10 kN by default") {
  const WebbingMaterial m;
  CHECK(m.tension_N(0.10) == doctest::Approx(10e3));
  CHECK(m.tension_N(-0.01) == 0);
  const WebbingMaterial toe{{0.02, 0.10}, {1000, 11000}};
  CHECK(toe.tension_N(0.01) == doctest::Approx(500));
  CHECK(toe.tension_N(0.06) == doctest::Approx(6000));
  CHECK(toe.tension_N(0.12) == doctest::Approx(13500));  // the last slope continues
  for (double f : {0.0, 300.0, 1000.0, 7000.0, 20000.0})
    CHECK(toe.tension_N(toe.strain_at(f)) == doctest::Approx(f));
}

TEST_CASE("a belt never pushes: a shortened span carries no force") {
  Belts belts({straight_belt()}, nullptr, no_tissue(), no_tissue());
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
  Belts belts({straight_belt()}, nullptr, no_tissue(), no_tissue());
  tension(belts, 1.0, 0.0, 0);
  engine::Loads loads = engine::Loads::zero(1);
  belts.add_loads(body_at(1.2, 0.001), loads);
  CHECK(loads.force_W_N[0].x() == doctest::Approx(-belts.tension_N(0, 0)));
  CHECK(loads.torque_W_Nm[0].norm() == 0);  // the point is at the centre of mass
}

// A webbing from an anchor at the origin over a ring at (1, 0, 0) to a point on the body, the
// body placed so that the webbing wraps the ring by beta: the body end at angle beta from the
// straight-on direction, 1 m beyond the ring.
BeltSpec ring_belt(double mu_static, double mu_dynamic) {
  BeltSpec b;
  b.name = "ring";
  BeltPoint ring{-1, {1, 0, 0}, "ring", true, mu_static, mu_dynamic};
  b.points = {{-1, {0, 0, 0}, "anchor"}, ring, {0, {0, 0, 0}, "body"}};
  b.span_names = {"slack_side", "tight_side"};
  b.material = linear_webbing();
  b.damping_Ns_per_m = 0;
  return b;
}

Eigen::Vector3d beyond_ring(double beta, double reach_m) {
  return Eigen::Vector3d(1, 0, 0) + reach_m * Eigen::Vector3d(std::cos(beta), std::sin(beta), 0);
}

TEST_CASE("capstan: a ring holds a tension ratio up to exp(mu beta), then the webbing slides") {
  for (double beta_deg : {90.0, 180.0}) {
    CAPTURE(beta_deg);
    const double beta = beta_deg * M_PI / 180;
    const double mu = 0.2;  // static = dynamic here: the ratio while sliding is the limit
    Belts belts({ring_belt(mu, mu)}, nullptr, no_tissue(), no_tissue());
    engine::Loads loads = engine::Loads::zero(1);
    // Snug with the body end 1 m beyond the ring, then pull it out by up to 30 mm.
    belts.add_loads(body_at(beyond_ring(beta, 1.0), 0), loads);
    double ratio_max = 0;
    for (int i = 1; i <= 30; ++i) {
      belts.add_loads(body_at(beyond_ring(beta, 1.0 + 0.001 * i), 1e-4 * i), loads);
      ratio_max = std::max(ratio_max, belts.tension_N(0, 1) / belts.tension_N(0, 0));
    }
    // The published ratios (the note: 1.37 at 90 deg, 1.87 at 180 deg with mu = 0.2); the
    // solver balances to 1e-9 m of 1 m spans, far inside the 1 % asked for.
    CHECK(belts.tension_N(0, 1) / belts.tension_N(0, 0) ==
          doctest::Approx(std::exp(mu * beta)).epsilon(0.01));
    CHECK(ratio_max <= std::exp(mu * beta) * 1.0001);
    CHECK(belts.slid_m(0, 1) > 0);  // webbing came over the ring toward the body
  }
}

TEST_CASE("capstan: the webbing sticks while the ratio lies within exp(+-mu beta)") {
  const double beta = M_PI / 2, mu = 0.3;
  Belts belts({ring_belt(mu, mu)}, nullptr, no_tissue(), no_tissue());
  engine::Loads loads = engine::Loads::zero(1);
  belts.add_loads(body_at(beyond_ring(beta, 1.0), 0), loads);
  belts.add_loads(body_at(beyond_ring(beta, 1.02), 1e-4), loads);  // slides toward the body
  const double slid = belts.slid_m(0, 1);
  const double tight = belts.tension_N(0, 1), slack = belts.tension_N(0, 0);
  // Easing the pull by a little lowers the tight side below exp(mu beta) times the slack side:
  // nothing slides, the slack side keeps its tension.
  belts.add_loads(body_at(beyond_ring(beta, 1.019), 2e-4), loads);
  CHECK(belts.slid_m(0, 1) == slid);
  CHECK(belts.tension_N(0, 0) == doctest::Approx(slack));
  CHECK(belts.tension_N(0, 1) < tight);
  // Easing it far enough that the slack side is the tighter by more than exp(mu beta) makes the
  // webbing slide back over the ring until the ratio holds the other way.
  belts.add_loads(body_at(beyond_ring(beta, 1.012), 3e-4), loads);
  CHECK(belts.slid_m(0, 1) < slid);
  CHECK(belts.tension_N(0, 0) / belts.tension_N(0, 1) ==
        doctest::Approx(std::exp(mu * beta)).epsilon(1e-4));
}

// Returns the largest rise (N) of the ring belt's slack side in one step as its body end (wrap
// 90 degrees) is pulled out from the ring by 0.1 mm a step for 60 steps (the webbing slides),
// eased back 0.5 mm (it sticks) and pulled out again for 60 steps, with those frictions.
double largest_slack_side_rise_N(double mu_static, double mu_dynamic) {
  const double beta = M_PI / 2;
  Belts belts({ring_belt(mu_static, mu_dynamic)}, nullptr, no_tissue(), no_tissue());
  engine::Loads loads = engine::Loads::zero(1);
  belts.add_loads(body_at(beyond_ring(beta, 1.0), 0), loads);
  double reach_m = 1.0, t_s = 0, last = 0, largest = 0;
  const auto step = [&](double by_m) {
    reach_m += by_m;
    t_s += 1e-4;
    belts.add_loads(body_at(beyond_ring(beta, reach_m), t_s), loads);
    largest = std::max(largest, belts.tension_N(0, 0) - last);
    last = belts.tension_N(0, 0);
  };
  for (int i = 0; i < 60; ++i) step(1e-4);
  step(-5e-4);
  for (int i = 0; i < 60; ++i) step(1e-4);
  return largest;
}

TEST_CASE("webbing with one friction coefficient starts to slide without a tension step") {
  // The tight side's 1 m span stretches by the pull's 0.1 mm a step: 1e5 N/m x 1e-4 m = 10 N a
  // step. Sliding passes part of it to the slack side, never more: with one coefficient the slack
  // side rises by at most that in any step, also where the webbing, stuck after the ease, starts
  // to slide again. With static friction above dynamic, the massless webbing slips there from
  // the sticking balance (ratio exp(mu_s beta)) to the sliding one (exp(mu_d beta)) within one
  // step: the slack side jumps, by more than twice what one step's pull can pass on
  // (docs/restraints.md: why the defaults have one coefficient).
  CHECK(largest_slack_side_rise_N(0.3, 0.3) <= 10 * (1 + 1e-9));
  CHECK(largest_slack_side_rise_N(0.3, 0.2) > 2 * 10);
}

TEST_CASE("webbing slides without being made or lost: its free length is conserved") {
  BeltSpec b = ring_belt(0.1, 0.05);
  b.points.push_back({-1, {0, -1, 0}, "anchor"});  // the body point inside, an anchor at the end
  b.points[2].slides = true;
  b.points[2].friction_static = 0.5;
  b.points[2].friction_dynamic = 0.4;
  b.span_names.push_back("return");
  Belts belts({b}, nullptr, no_tissue(), no_tissue());
  engine::Loads loads = engine::Loads::zero(1);
  belts.add_loads(body_at({1, 1, 0}, 0), loads);
  const double total = belts.free_length_m(0);
  for (int i = 1; i <= 50; ++i) {
    const double s = 0.001 * i;
    belts.add_loads(body_at({1 + 0.5 * s, 1 + s, 0.3 * s}, 1e-4 * i), loads);
    CHECK(belts.free_length_m(0) == doctest::Approx(total).epsilon(1e-12));
  }
  CHECK(std::abs(belts.slid_m(0, 1)) + std::abs(belts.slid_m(0, 2)) > 1e-4);
}

// A belt from a retractor at the origin over a frictionless ring at (1, 0, 0) to a body point
// 1 m beyond it at 90 degrees.
BeltSpec retractor_belt() {
  BeltSpec b = ring_belt(0, 0);
  b.retractor.enabled = true;
  b.span_names = {"retractor", "body_side"};
  return b;
}

TEST_CASE("a load limiter bounds the tension of the whole belt, not of one span") {
  BeltSpec spec = retractor_belt();
  spec.load_limiter.enabled = true;
  spec.load_limiter.force_N = {4000};
  Belts belts({spec}, nullptr, no_tissue(), no_tissue());
  engine::Loads loads = engine::Loads::zero(1);
  belts.add_loads(body_at(beyond_ring(M_PI / 2, 1.0), 0), loads);
  double peak = 0;
  for (int i = 1; i <= 300; ++i) {
    belts.add_loads(body_at(beyond_ring(M_PI / 2, 1.0 + 0.001 * i), 1e-4 * i), loads);
    peak = std::max({peak, belts.tension_N(0, 0), belts.tension_N(0, 1)});
  }
  // The frictionless ring passes the limit on: both spans at 4 kN, balanced to 1e-9 m.
  CHECK(peak == doctest::Approx(4000).epsilon(1e-6));
  CHECK(belts.tension_N(0, 1) == doctest::Approx(4000).epsilon(1e-6));
  // 300 mm pulled: the webbing, 2.3 m long at 4 % strain, has a free length of 2.3 / 1.04 m, so
  // the retractor paid out all of it beyond the 2 m it started with.
  CHECK(belts.payout_m(0) == doctest::Approx((2.0 + 0.3) / 1.04 - 2.0).epsilon(1e-6));
}

TEST_CASE("a progressive load limiter follows its force-payout table, a two-stage one switches") {
  LoadLimiter l;
  l.enabled = true;
  l.payout_m = {0, 0.1};
  l.force_N = {3000, 5000};
  CHECK(l.force_at(0.05, 0) == doctest::Approx(4000));
  CHECK(l.force_at(0.3, 0) == doctest::Approx(5000));
  l.switch_s = 0.05;
  l.switched_force_N = 2000;
  CHECK(l.force_at(0.05, 0.06) == doctest::Approx(2000));
  BeltSpec spec = retractor_belt();
  spec.load_limiter = l;
  Belts belts({spec}, nullptr, no_tissue(), no_tissue());
  engine::Loads loads = engine::Loads::zero(1);
  belts.add_loads(body_at(beyond_ring(M_PI / 2, 1.0), 0), loads);
  for (int i = 1; i <= 400; ++i) {
    const double t = 1e-4 * i;
    belts.add_loads(body_at(beyond_ring(M_PI / 2, 1.0 + 0.001 * i), t), loads);
    if (belts.payout_m(0) > 0.001) {
      CAPTURE(t);
      const double limit = l.force_at(belts.payout_m(0), t);
      CHECK(belts.tension_N(0, 0) == doctest::Approx(limit).epsilon(1e-3));
    }
  }
}

TEST_CASE("a pretensioner pulls webbing in after it fires, up to its force cap") {
  BeltSpec spec = straight_belt();
  spec.slack_m = 0;
  spec.pretensioner = {true, 0.001, 0.08, 0.008, 2000};
  Belts belts({spec}, nullptr, no_tissue(), no_tissue());
  CHECK(tension(belts, 1.0, 0.0, 0) == 0);
  CHECK(tension(belts, 1.0, 0.0005, 0) == 0);  // not fired yet
  double peak = 0;
  for (double t = 0.001; t < 0.02; t += 0.0005) peak = std::max(peak, tension(belts, 1.0, t, 0));
  CHECK(peak == doctest::Approx(2000));
  CHECK(belts.payout_m(0) < 0);  // pulled in
}

TEST_CASE("a buckle pretensioner draws its ring until the two spans carry its force cap") {
  // An anchor at the origin, the tongue (a frictionless ring) at x = 1 m, the body 1 m beyond:
  // drawing the tongue sideways by s stretches both spans by sqrt(1 + s^2) - 1.
  BeltSpec b = ring_belt(0, 0);
  b.points[2].p_m.setZero();
  b.buckle_pretensioner = {true, 1, {0, -1, 0}, 0.0, 0.1, 0.01, 600};
  Belts belts({b}, nullptr, no_tissue(), no_tissue());
  engine::Loads loads = engine::Loads::zero(1);
  for (int i = 0; i <= 200; ++i) belts.add_loads(body_at(2.0, 1e-4 * i), loads);
  const double stroke = belts.buckle_stroke_m(0);
  const double sum = belts.tension_N(0, 0) + belts.tension_N(0, 1);
  MESSAGE("stroke " << stroke << " m, spans " << sum << " N together");
  // It stops short of its 100 mm once the spans reach 600 N (T = EA (sqrt(1 + s^2) - 1) for
  // each: s = 77 mm), judged on the last step: one 1 mm step adds at most 16 N.
  CHECK(stroke < 0.1);
  CHECK(sum >= 600);
  CHECK(sum < 620);
  CHECK(belts.tension_N(0, 0) ==
        doctest::Approx(1e5 * (std::hypot(1.0, stroke) - 1)).epsilon(1e-6));
}

// A belt from an anchor behind the body at (-1, 0, -1) to one at (-1, 0, 1), through a point on
// the body that rides along z from `from_m` to `to_m` (body frame) with Coulomb friction mu on
// the body, and that the webbing slides through without friction (`slides`) or is tied to.
BeltSpec track_belt(const Eigen::Vector3d& from_m, const Eigen::Vector3d& to_m, double mu,
                    bool slides) {
  BeltSpec b;
  b.name = "track";
  BeltPoint p{0, from_m, "body", slides, 0, 0};
  p.tracked = true;
  p.track_end_m = to_m;
  p.track_friction = mu;
  b.points = {{-1, {-1, 0, -1}, "anchor"}, p, {-1, {-1, 0, 1}, "anchor"}};
  b.span_names = {"a", "b"};
  b.material = linear_webbing();
  b.damping_Ns_per_m = 0;
  return b;
}

TEST_CASE("webbing on a track rides across the body until its pull meets friction or goes") {
  // A point on the body, free to ride along z from its start (0, 0, 0.5) to (0, 0, -0.5), between
  // anchors behind it at (-1, 0, -1) and (-1, 0, 1); frictionless along the webbing, so both
  // spans carry one tension T. At height z the pull is T (e_a + e_b): along z it is
  // T ((-1 - z) / r_a + (1 - z) / r_b), across it T (1 / r_a + 1 / r_b), r the spans' lengths.
  // Riding down toward the middle shortens the webbing's path r_a + r_b, so its tension falls as
  // it rides: the point comes to rest where the first is mu times the second, or, if the
  // webbing goes slack first (its path as long as its free length), there.
  for (double mu : {0.0, 0.2}) {
    CAPTURE(mu);
    Belts belts({track_belt({0, 0, 0.5}, {0, 0, -0.5}, mu, true)}, nullptr, no_tissue(),
                no_tissue());
    engine::Loads loads = engine::Loads::zero(1);
    belts.add_loads(body_at(0.0, 0), loads);  // snug
    const double free_m = belts.free_length_m(0);
    belts.add_loads(body_at(0.05, 1e-4), loads);  // into the webbing: it is tensioned
    for (int i = 2; i < 50; ++i) belts.add_loads(body_at(0.05, 1e-4 * i), loads);
    const double z = 0.5 - belts.track_m(0, 1);  // where the point came to rest
    const double x = 0.05;                       // the body's, and so the point's, x
    const double ra = std::hypot(1 + x, 1 + z), rb = std::hypot(1 + x, 1 - z);
    const double along = (-1 - z) / ra + (1 - z) / rb, across = (1 + x) * (1 / ra + 1 / rb);
    const double tension = belts.tension_N(0, 0);
    MESSAGE("rests at z = " << z << " under " << tension << " N");
    CHECK(z < 0.5);
    if (mu == 0) {
      // No friction: it rides until the webbing goes slack, and no pull is left to carry it on
      // to the middle, z = 0. The ride ends where its pull, about a third of the tension here,
      // is under 0.1 N: the tension under 1 N, the path its free length stretched by it.
      CHECK(z > 0);
      CHECK(tension < 1.0);
      CHECK(std::abs(ra + rb - free_m * (1 + tension / 1e5)) < 1e-9);
    } else {
      // Friction holds it while the webbing is still taut, where |along| = mu across, to the
      // track solver's 0.1 um.
      CHECK(tension > 100);
      CHECK(std::abs(along) == doctest::Approx(mu * across).epsilon(1e-4).scale(1e-6));
    }
  }
}

TEST_CASE("webbing on a track rests where friction holds the pull of the tensions it leaves") {
  // A point tied to the webbing (each span stretches on its own), free to ride down a track from
  // (0, 0, -0.2) toward (0, 0, -0.9), between anchors behind it at (-1, 0, -1) and (-1, 0, 1).
  // As the body moves forward 1 mm a step the shorter, lower span (a) stretches more and pulls
  // the point down the track; riding down shortens that span and lengthens the other, so the
  // pull that moves the point falls as it rides. Wherever it stands after a step, the tensions the
  // belt reports must hold it: the pull along the track at most mu times the pull across it, and
  // equal to it where the point rode (Coulomb friction of the webbing on the body, the law the ride
  // solves).
  const double mu = 0.05;
  Belts belts({track_belt({0, 0, -0.2}, {0, 0, -0.9}, mu, false)}, nullptr, no_tissue(),
              no_tissue());
  engine::Loads loads = engine::Loads::zero(1);
  double rode_m = 0, worst_N = 0;
  int rides = 0;
  for (int i = 0; i <= 60; ++i) {
    const double x = 1e-3 * i, before_m = belts.track_m(0, 1);
    belts.add_loads(body_at(x, 1e-4 * i), loads);
    const double z = -0.2 - belts.track_m(0, 1);
    const Eigen::Vector3d at{x, 0, z};
    const Eigen::Vector3d f =
        belts.tension_N(0, 0) * (Eigen::Vector3d(-1, 0, -1) - at).normalized() +
        belts.tension_N(0, 1) * (Eigen::Vector3d(-1, 0, 1) - at).normalized();
    const double along = -f.z(), across = std::hypot(f.x(), f.y());
    CHECK(along <= mu * across + 0.1);  // the ride's force tolerance (below)
    if (belts.track_m(0, 1) > before_m + 1e-9) {
      ++rides;
      rode_m += belts.track_m(0, 1) - before_m;
      worst_N = std::max(worst_N, std::abs(along - mu * across));
    }
  }
  MESSAGE("rode " << 1e3 * rode_m << " mm in " << rides << " steps; worst |along - mu across| "
                  << worst_N << " N at tensions of " << belts.tension_N(0, 0) << " N");
  CHECK(rides > 10);
  CHECK(rode_m > 1e-3);
  // The ride stops within 0.1 N of the balance (or 0.1 um of it: the pull changes about
  // EA / l = 7e4 N/m with the ride, 7 mN); riding under the last step's tensions instead, the
  // point is left with 3-20 N more pull than its friction holds after every step.
  CHECK(worst_N <= 0.1);
}

TEST_CASE("an emergency-locking retractor reels freely until 0.7 g, then locks within 25 mm") {
  engine::PulseSpec p;
  p.shape = engine::PulseShape::table;
  p.table_time_s = {0, 0.0105, 0.0105001, 1};
  p.table_accel_g = {-0.5, -0.5, -1.0, -1.0};  // 0.5 g, then 1 g from 10.5 ms
  p.scale_table_to_speed = false;
  const engine::Pulse pulse(p);
  BeltSpec spec = straight_belt();
  spec.slack_m = 0;
  spec.retractor.lock = LockSensor::vehicle;
  Belts belts({spec}, &pulse, no_tissue(), no_tissue());
  double x = 1.0;
  CHECK(tension(belts, x, 0.0, 0) == 0);
  // 1 mm a step (10 m/s) out of the retractor: free under 0.5 g however far the body goes.
  for (int i = 1; i <= 100; ++i) CHECK(tension(belts, x += 0.001, 1e-4 * i, 0) == 0);
  CHECK(belts.payout_m(0) == doctest::Approx(0.1));
  double locked_at = -1;
  for (int i = 101; i <= 200; ++i) {
    const double payout = belts.payout_m(0);
    if (tension(belts, x += 0.001, 1e-4 * i, 0) > 0 && locked_at < 0) locked_at = payout;
  }
  // Sensed in the step at 10.6 ms, with 105 mm out: locked 25 mm later (to one 1 mm step).
  CHECK(locked_at == doctest::Approx(0.105 + 0.025).epsilon(0.008));
}

TEST_CASE("a locked spool's film-spool effect yields webbing in proportion to tension") {
  BeltSpec spec = straight_belt();
  spec.slack_m = 0;
  spec.retractor.film_spool_m = 0.02;
  spec.retractor.film_spool_force_N = 2000;
  Belts belts({spec}, nullptr, no_tissue(), no_tissue());
  tension(belts, 1.0, 0.0, 0);
  const double t = tension(belts, 1.02, 1e-4, 0);
  // T = EA (l - u) / u with u = 1 + y and y = 0.02 T / 2000 (below 2 kN): solved exactly.
  CHECK(belts.payout_m(0) == doctest::Approx(0.02 * t / 2000).epsilon(1e-6));
  CHECK(t == doctest::Approx(1e5 * (1.02 / (1 + belts.payout_m(0)) - 1)).epsilon(1e-6));
  // Past the film spool's force the spool is rigid: all 20 mm yielded, no more.
  tension(belts, 1.2, 2e-4, 0);
  CHECK(belts.payout_m(0) == doctest::Approx(0.02));
}

}  // namespace
}  // namespace occsim::restraints
