// Contact friction in motion (engine/contact.h), a single free segment stepped by Bullet on a
// slope against the closed forms of rigid-body mechanics: a sphere that sticks rolls without
// slipping, one on a slope too steep for its friction slides and spins as Coulomb says, and one
// pushed along a floor holds below mu N and slides above it as Coulomb says, whatever the step;
// and a segment lying on a face stops rocking.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "engine/contact.h"
#include "engine/solid_support.h"
#include "engine/uniform_field.h"
#include "engine/world.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

constexpr double kG = 9.80665;

// One segment of the p50 body on a slope of angle theta that falls along +x (W: z down), a firm
// surface (100 kN/m, 500 N s/m) of friction mu. The segment starts at rest touching the
// slope with its point deepest along the slope's inward normal, oriented R_WS.
struct Slope {
  body::BodyModel model = test::composite_model("p50");
  Articulation a;
  Eigen::Vector3d n_W, down_W;  // the slope's outward normal and its line of fall
  const body::Solid* solid;
  std::unique_ptr<World> world;
  std::unique_ptr<Contacts> contacts;
  UniformField gravity;
  Slope(body::Segment s, double theta_rad, double mu, const Eigen::Matrix3d& R_WS, double dt_s)
      : a(single_segment_articulation(model, s)),
        n_W(std::sin(theta_rad), 0, -std::cos(theta_rad)),
        down_W(std::cos(theta_rad), 0, std::sin(theta_rad)),
        gravity(a, {0, 0, kG}, nullptr) {
    ContactSurface slope;
    slope.name = "slope";
    slope.faces = {{Eigen::Vector3d::Zero(), n_W, down_W, Eigen::Vector2d::Zero()}};
    slope.characteristic = {{0, 0.01}, {0, 1000}, 2e5, 500, 0.001, mu};
    InitialPose pose;
    pose.R_PC.resize(1);
    pose.R_W_base = R_WS;
    solid = &model.segment(s).solid;
    pose.p_W_base_m = -R_WS * support_point_m(*solid, -R_WS.transpose() * n_W);
    world = std::make_unique<World>(model, a, pose, dt_s, false);
    contacts = std::make_unique<Contacts>(model, a, std::vector<ContactSurface>{slope}, dt_s);
  }
  // Steps for t_s seconds, pushing with push_W_N at the segment's point deepest into the slope;
  // returns the centre of mass's travel down the slope (m).
  double run(double t_s, const Eigen::Vector3d& push_W_N = Eigen::Vector3d::Zero()) {
    const Eigen::Vector3d p0 = world->state().links[0].p_WScm_m;
    Loads loads = Loads::zero(1);
    const long steps = std::lround(t_s / world->time_step_s());
    for (long i = 0; i < steps; ++i) {
      loads.clear();
      gravity.add_loads(world->state(), loads);
      loads.force_W_N[0] += push_W_N;
      const Eigen::Matrix3d& R = world->state().links[0].R_WS;
      const Eigen::Vector3d deepest_W = R * support_point_m(*solid, -R.transpose() * n_W);
      loads.torque_W_Nm[0] += deepest_W.cross(push_W_N);
      contacts->add_loads(world->state(), loads);
      world->step(loads);
    }
    return down_W.dot(world->state().links[0].p_WScm_m - p0);
  }
  double mass_kg() const { return a.links[0].mass_kg; }
  // The segment's moment of inertia (kg m^2) about its centre of mass, about the y axis.
  double inertia_y_kg_m2() const { return a.links[0].principal_inertia_kg_m2.y(); }
};

constexpr double kTheta = 20 * M_PI / 180;

TEST_CASE("a sphere on a slope its friction holds rolls without slipping at g sin / (1 + I/mr2)") {
  // Hanavan's hand is a sphere. Rolling, its contact point stays still: the stick spring carries
  // the friction that spins it, m g sin(theta) I / (I + m r^2), well below mu N.
  for (double dt : {1e-4, 5e-5}) {
    CAPTURE(dt);
    Slope s(body::Segment::r_hand, kTheta, 0.8, Eigen::Matrix3d::Identity(), dt);
    const double r = std::get<body::Sphere>(s.model.segment(body::Segment::r_hand).solid).radius_m;
    const double m = s.mass_kg(), I = s.inertia_y_kg_m2();
    const double a = kG * std::sin(kTheta) / (1 + I / (m * r * r));
    const double t = 0.3;
    // 0.2 % (0.03 % measured): the semi-implicit step (1 / n over n steps), the surface's
    // compliance (50 um under the hand's weight) and the spring's stretch (2 um).
    CHECK(s.run(t) == doctest::Approx(a * t * t / 2).epsilon(0.002).scale(0));
    const LinkState& ls = s.world->state().links[0];
    const Eigen::Vector3d v_contact = ls.v_WScm_mps + ls.w_WS_rad_s.cross(-r * s.n_W);
    // The contact point's speed against the centre's (0.7 m/s): the spring's creep, below 1 %.
    CHECK(v_contact.norm() < 0.01 * ls.v_WScm_mps.norm());
  }
}

TEST_CASE("a sphere on a slope too steep for its friction slides at g (sin - mu cos) and spins") {
  // Rolling would take friction m g sin(theta) I / (I + m r^2) = 0.29 m g sin(theta) for a
  // uniform sphere: mu = 0.05 < 0.29 tan(20 degrees) = 0.104 cannot give it. The centre then
  // accelerates at g (sin - mu cos), the sphere spins up at mu N r / I.
  Slope s(body::Segment::r_hand, kTheta, 0.05, Eigen::Matrix3d::Identity(), 1e-4);
  const double r = std::get<body::Sphere>(s.model.segment(body::Segment::r_hand).solid).radius_m;
  const double m = s.mass_kg(), I = s.inertia_y_kg_m2();
  const double mu = 0.05, t = 0.3;
  const double a = kG * (std::sin(kTheta) - mu * std::cos(kTheta));
  const double alpha = mu * m * kG * std::cos(kTheta) * r / I;
  // 0.2 % (0.04 % measured), as above.
  CHECK(s.run(t) == doctest::Approx(a * t * t / 2).epsilon(0.002).scale(0));
  CHECK(s.world->state().links[0].w_WS_rad_s.norm() ==
        doctest::Approx(alpha * t).epsilon(0.002).scale(0));
}

TEST_CASE("a segment pushed along a floor holds below mu N and slides at (P - mu N) / m above") {
  // The hand on a level floor, mu 0.5, pushed along x at its lowest point, where friction acts.
  // The model before the stick state capped friction per step and let it creep under a push
  // below mu N, at about P dt / (0.5 m_eff) (2.7 mm/s for 80 % of mu N at 1e-4 s, twice that at
  // 2e-4 s).
  for (double dt : {1e-4, 2e-4}) {
    CAPTURE(dt);
    Slope hold(body::Segment::r_hand, 0, 0.5, Eigen::Matrix3d::Identity(), dt);
    const double mu_N = 0.5 * hold.mass_kg() * kG;
    const double m = hold.mass_kg(), I = hold.inertia_y_kg_m2();
    const double r =
        std::get<body::Sphere>(hold.model.segment(body::Segment::r_hand).solid).radius_m;
    hold.run(0.2);  // settles on to the floor
    // Held: in the first second its point of contact moves by what the spring stretches,
    // 0.8 mu N / k (k = m_eff omega^2: 9 um for the hand at 200 Hz, 33 um at 2e-4 s, where
    // omega is lowered to kStickMaxOmegaStep / dt; its centre by less, as the hand also turns a
    // little), and in the next second by less than 0.1 um.
    const double omega = std::min(2 * M_PI * kStickFrequencyHz, kStickMaxOmegaStep / dt);
    const double stretch_m = 0.8 * mu_N * (1 / m + r * r / I) / (omega * omega);
    CHECK(std::abs(hold.run(1.0, {0.8 * mu_N, 0, 0})) <= stretch_m);
    CHECK(std::abs(hold.run(1.0, {0.8 * mu_N, 0, 0})) < 1e-7);
    // Pushed with twice mu N it slides, its centre at (P - mu N) / m; the net force at its lowest
    // point also spins it up, at r (P - mu N) / I.
    Slope slide(body::Segment::r_hand, 0, 0.5, Eigen::Matrix3d::Identity(), dt);
    slide.run(0.2);
    const double t = 0.2;
    const double travel_m = slide.run(t, {2 * mu_N, 0, 0});
    // 0.6 %: friction reaches mu N only once the spring has stretched to it, a few ms (1 / omega)
    // after the push starts, and meanwhile the hand gets ahead (0.2 % at 200 Hz, 0.4 % at
    // 103 Hz, measured).
    CHECK(travel_m == doctest::Approx(mu_N / m * t * t / 2).epsilon(0.006).scale(0));
    CHECK(slide.world->state().links[0].w_WS_rad_s.y() ==
          doctest::Approx(r * mu_N / I * t).epsilon(0.006).scale(0));
  }
}

TEST_CASE("a segment lying on a face, tipped and let go, stops rocking") {
  // The upper torso lying on its back on a level floor, pitched 1.7 degrees and released. Its
  // contact acts at one point, the weighted centre of its probes; the damping spread over the
  // probes as they are weighted (a moment about that point) damps the rocking the point alone
  // would not: without that moment it still rocked at 0.08 rad/s after 2 s without friction and
  // at 0.84 rad/s with friction 0.5 (engine/contact.h).
  Eigen::Matrix3d R_WS;
  R_WS.col(0) = Eigen::Vector3d(0, 0, -1);  // the half depth along the floor's normal: its back
  R_WS.col(2) = Eigen::Vector3d::UnitX();
  R_WS.col(1) = R_WS.col(2).cross(R_WS.col(0));
  R_WS = Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_WS;
  for (double mu : {0.0, 0.5}) {
    CAPTURE(mu);
    Slope s(body::Segment::upper_torso, 0, mu, R_WS, 1e-4);
    s.run(2.0);
    // 1e-3 rad/s: 1 % of the rate the rocking had left without the moment; measured 1e-12 and
    // 1e-4 rad/s.
    CHECK(s.world->state().links[0].w_WS_rad_s.norm() < 1e-3);
  }
}

}  // namespace
}  // namespace occsim::engine
