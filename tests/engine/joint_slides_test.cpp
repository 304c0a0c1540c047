// Sliding joints (engine/articulation.h, engine/joint_slides.h): a head whose neck centre slides
// along the upper torso's axis, and a forearm whose elbow slides stiffly, against closed forms
// and Newton's second law.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>

#include "engine/joint_angles.h"
#include "engine/joint_slides.h"
#include "engine/pulse.h"
#include "engine/section_load.h"
#include "engine/uniform_field.h"
#include "engine/world.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

using body::Joint;

constexpr double kDt = 1e-4;  // s

// The p50's head on its neck, the upper torso welded to the world (W parallel to it: x forward,
// z down), the neck centre sliding along the torso's z at k N/m and c N s/m.
struct Neck {
  body::BodyModel model = test::composite_model("p50");
  std::array<JointResistance, body::kJointCount> law{};
  Articulation a;
  Neck(double k_N_per_m, double c_Ns_per_m) {
    JointResistance& neck = law[body::index_of(Joint::neck)];
    neck.slide_stiffness_N_per_m = {0, 0, k_N_per_m};
    neck.slide_damping_Ns_per_m = {0, 0, c_Ns_per_m};
    a = with_sliding_joints(single_joint_articulation(model, Joint::neck), law);
  }
  double head_mass_kg() const { return a.links[1].mass_kg; }
};

// Steps the neck under a force on the head's centre of mass along z (N, W) for duration_s;
// `observe` sees the state and loads of every step before it is taken.
void run(Neck& n, double force_z_N, double duration_s,
         const std::function<void(const BodyState&, const Loads&)>& observe) {
  std::array<Eigen::Vector3d, body::kJointCount> angles;
  for (Eigen::Vector3d& v : angles) v.setZero();
  World world(n.model, n.a, initial_pose_from_angles(n.a, angles, Eigen::Matrix3d::Identity(), {}),
              kDt, false);
  JointSlides slides(n.a, n.law);
  Loads loads = Loads::zero(n.a.links.size());
  for (long i = 0; i < std::lround(duration_s / kDt); ++i) {
    loads.clear();
    loads.force_W_N[1].z() += force_z_N;
    slides.add_loads(world.state(), loads);
    observe(world.state(), loads);
    world.step(loads);
  }
}

TEST_CASE("a head on a neck sliding along the torso's axis oscillates at sqrt(k / m) about F / k") {
  Neck n(50000, 0);
  const double F = 100;  // N, along the line through the neck centre and the head's centre
  const double k = 50000;
  const double period_s = 2 * M_PI * std::sqrt(n.head_mass_kg() / k);
  double most_m = 0, most_rotation = 0, most_across_m = 0, last_rate = 0, first_turn = -1,
         second_turn = -1;
  run(n, F, 2.2 * period_s, [&](const BodyState& s, const Loads&) {
    const JointState& j = s.joints[1];
    most_m = std::max(most_m, j.slide_P_m.z());
    most_rotation = std::max(most_rotation, j.q_rad.norm());
    // Turning points from the top down: the rate crosses zero downward.
    if (last_rate > 0 && j.slide_rate_P_mps.z() <= 0)
      (first_turn < 0 ? first_turn : second_turn) = s.time_s;
    last_rate = j.slide_rate_P_mps.z();
    most_across_m = std::max(most_across_m, j.slide_P_m.head<2>().norm());
  });
  CHECK(most_across_m == 0.0);  // only z slides
  // Undamped from rest at s = 0: s(t) = (F / k)(1 - cos w t), up to 2 F / k. The slivers' 1e-4 of
  // the head's mass lengthen the period by 5e-5 and semi-implicit Euler's step error is
  // (w dt)^2 / 24 = 4e-6: 1e-3 covers the step's quantisation of the turning points (dt over the
  // 0.07 s period) with margin.
  CHECK(most_m == doctest::Approx(2 * F / k).epsilon(1e-3));
  REQUIRE(second_turn > 0);
  CHECK(second_turn - first_turn == doctest::Approx(period_s).epsilon(2e-3));
  // The force acts on the line of the slide: the head does not turn.
  CHECK(most_rotation < 1e-9);
}

TEST_CASE("a damped sliding neck comes to rest at F / k, carrying F across its section") {
  Neck n(50000, 300);
  const double F = -250;  // pulling the head away from the torso: tension
  BodyState last;
  run(n, F, 1.0, [&](const BodyState& s, const Loads&) { last = s; });
  CHECK(last.joints[1].slide_P_m.z() == doctest::Approx(F / 50000).epsilon(1e-9));
  // At rest the section through the neck carries the force that holds the head: -F on it.
  std::vector<SectionLoad> section;
  Loads held = Loads::zero(2);
  held.force_W_N[1].z() = F;
  const std::vector<Eigen::Vector3d> none(2, Eigen::Vector3d::Zero());
  joint_loads(n.a, last, held, none, none, section);
  CHECK(section[1].force_N.z() == doctest::Approx(-F).epsilon(1e-9));
}

TEST_CASE(
    "the section load through a sliding neck is its spring's and dashpot's force, step by step") {
  // Newton's second law on the head: m a - F_applied is what the neck exerts, and along the
  // slide that is the law's force alone (the prismatic joint transmits nothing else along it).
  Neck n(80000, 200);
  const double F = 150;
  std::vector<Eigen::Vector3d> velocity;
  std::vector<double> law_N;
  run(n, F, 0.1, [&](const BodyState& s, const Loads& loads) {
    velocity.push_back(s.links[1].v_WScm_mps);
    law_N.push_back(loads.joint_slide_force_P_N[1].z());
  });
  double worst = 0;
  for (std::size_t i = 0; i + 1 < velocity.size(); ++i) {
    const double accel = (velocity[i + 1] - velocity[i]).z() / kDt;
    worst = std::max(worst, std::abs(n.head_mass_kg() * accel - F - law_N[i]));
  }
  // What the law's force also accelerates, the slivers (1e-4 of the head's 5.8 kg, here at up to
  // 30 m/s^2: 0.017 N), and rounding: 0.05 N, of forces up to 300 N.
  CHECK(worst < 0.05);
}

TEST_CASE("a forearm on an elbow that slides stiffly swings as on a fixed elbow") {
  // The pivot's place and the spherical joint after the sliders: stiff slides along all three
  // of the upper arm's axes leave the passive pendulum's closed-form period (as
  // single_joint_test checks it on a fixed elbow).
  const body::BodyModel model = test::composite_model("p50");
  std::array<JointResistance, body::kJointCount> law{};
  law[body::index_of(Joint::r_elbow)].slide_stiffness_N_per_m = {2e6, 2e6, 2e6};
  law[body::index_of(Joint::r_elbow)].slide_damping_Ns_per_m = {500, 500, 500};
  const Articulation a = with_sliding_joints(single_joint_articulation(model, Joint::r_elbow), law);
  const Link& forearm = a.links[1];
  const double d = forearm.pivot_in_child_m.norm();
  const double inertia = forearm.principal_inertia_kg_m2.y() + forearm.mass_kg * d * d;
  const double period_s = 2 * M_PI * std::sqrt(inertia / (forearm.mass_kg * kStandardGravity * d));
  std::array<Eigen::Vector3d, body::kJointCount> angles;
  for (Eigen::Vector3d& v : angles) v.setZero();
  angles[body::index_of(Joint::r_elbow)] = {2 * M_PI / 180, 0, 0};
  World world(model, a, initial_pose_from_angles(a, angles, Eigen::Matrix3d::Identity(), {}), kDt,
              false);
  UniformField field(a, {0, 0, kStandardGravity}, nullptr);
  JointSlides slides(a, law);
  Loads loads = Loads::zero(2);
  test::UpwardCrossings crossings{kDt};
  for (long i = 0; i < std::lround(4 * period_s / kDt); ++i) {
    loads.clear();
    field.add_loads(world.state(), loads);
    slides.add_loads(world.state(), loads);
    world.step(loads);
    crossings(world.state().time_s,
              anatomical_angles_rad(Joint::r_elbow, world.state().joints[1].R_PC)[kFlexion]);
  }
  REQUIRE(crossings.times.size() >= 3);
  // The slides give under the forearm's weight and swing by m g / k = 8e-6 m, 3e-5 of the lever:
  // with single_joint_test's 2e-4 for the amplitude and the step, 3e-4.
  CHECK(crossings.times.back() - crossings.times[crossings.times.size() - 2] ==
        doctest::Approx(period_s).epsilon(3e-4));
}

TEST_CASE("a world with a sliding joint goes on bit for bit from its snapshot") {
  Neck n(30000, 100);
  std::array<Eigen::Vector3d, body::kJointCount> angles;
  for (Eigen::Vector3d& v : angles) v.setZero();
  angles[body::index_of(Joint::neck)] = {0.3, 0.1, 0};
  const InitialPose pose = initial_pose_from_angles(n.a, angles, Eigen::Matrix3d::Identity(), {});
  World first(n.model, n.a, pose, kDt, false), second(n.model, n.a, pose, kDt, false);
  JointSlides slides(n.a, n.law);
  UniformField field(n.a, {0, 0, kStandardGravity}, nullptr);
  Loads loads = Loads::zero(2);
  const auto step = [&](World& w) {
    loads.clear();
    field.add_loads(w.state(), loads);
    slides.add_loads(w.state(), loads);
    w.step(loads);
  };
  for (int i = 0; i < 300; ++i) step(first);
  REQUIRE(first.state().joints[1].slide_P_m.z() != 0);
  second.restore(first.snapshot(), first.state().time_s);
  for (int i = 0; i < 300; ++i) {
    step(first);
    step(second);
  }
  const auto bits = [](double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  for (int i = 0; i < 3; ++i) {
    CHECK(bits(first.state().links[1].p_WScm_m[i]) == bits(second.state().links[1].p_WScm_m[i]));
    CHECK(bits(first.state().joints[1].slide_P_m[i]) ==
          bits(second.state().joints[1].slide_P_m[i]));
  }
}

TEST_CASE("only the axes with a slide stiffness slide, and each has its channels") {
  Neck n(30000, 100);
  CHECK(n.a.links[1].slides == std::array<bool, 3>{false, false, true});
  CHECK_FALSE(n.a.links[0].slides_at_all());
  const JointSlides slides(n.a, n.law);
  CHECK(slides.channel_names() == std::vector<std::string>{"neck_slide_z_mm", "neck_slide_z_N"});
}

}  // namespace
}  // namespace occsim::engine
