// Joint loads (engine/section_load.h, one leaf-to-root Newton-Euler pass) against closed forms:
// a forearm hanging at rest, one held still at an angle, one swinging through the bottom of its
// arc, and a whole body falling freely (Einstein's elevator: no joint carries anything).
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "engine/joint_angles.h"
#include "engine/passive_joints.h"
#include "engine/section_load.h"
#include "engine/uniform_field.h"
#include "engine/world.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

using body::Joint;

constexpr double kG = 9.80665;
constexpr double kDt = 1e-4;

// Steps a world under gravity (W z down) and joint resistance; `observe` gets every step's joint
// loads and the state the step ended in.
void run(const body::BodyModel& model, const Articulation& a, const InitialPose& pose,
         const std::array<JointResistance, body::kJointCount>& resistance, double duration_s,
         const std::function<void(const std::vector<SectionLoad>&, const BodyState&)>& observe) {
  World world(model, a, pose, kDt, false);
  const PrescribedMotion no_motion;
  UniformField field(a, {0, 0, kG}, nullptr);
  PassiveJoints joints(a, resistance, no_motion);
  Loads loads = Loads::zero(a.links.size());
  std::vector<Eigen::Vector3d> accel(a.links.size()), alpha(a.links.size());
  std::vector<SectionLoad> sections;
  for (long n = 0; n < std::lround(duration_s / kDt); ++n) {
    const BodyState before = world.state();
    loads.clear();
    field.add_loads(before, loads);
    joints.add_loads(before, loads);
    world.step(loads);
    // As the recorder does: the step's accelerations are its change of velocity over dt.
    for (std::size_t k = 0; k < a.links.size(); ++k) {
      accel[k] = (world.state().links[k].v_WScm_mps - before.links[k].v_WScm_mps) / kDt;
      alpha[k] = (world.state().links[k].w_WS_rad_s - before.links[k].w_WS_rad_s) / kDt;
    }
    joint_loads(a, before, loads, accel, alpha, sections);
    observe(sections, world.state());
  }
}

struct Elbow {
  body::BodyModel model = test::composite_model("p50");
  Articulation a = single_joint_articulation(model, Joint::r_elbow);
  double m = a.links[1].mass_kg;
  double d = a.links[1].pivot_in_child_m.norm();  // elbow to the forearm's centre of mass
  double inertia_about_elbow = a.links[1].principal_inertia_kg_m2.y() + m * d * d;
  std::array<JointResistance, body::kJointCount> free{};

  InitialPose flexed(double flexion_rad) const {
    std::array<Eigen::Vector3d, body::kJointCount> angles;
    for (auto& v : angles) v.setZero();
    angles[body::index_of(Joint::r_elbow)] = {flexion_rad, 0, 0};
    return initial_pose_from_angles(a, angles, Eigen::Matrix3d::Identity(), {0, 0, 0});
  }
};

double flexion_rad(const BodyState& s) {
  return anatomical_angles_rad(Joint::r_elbow, s.joints[1].R_PC)[kFlexion];
}

TEST_CASE("a forearm hanging at rest: the elbow carries its weight and no moment") {
  Elbow e;
  SectionLoad last{};
  run(e.model, e.a, e.flexed(0), e.free, 0.05,
      [&](const std::vector<SectionLoad>& l, const BodyState&) { last = l[1]; });
  // The upper arm pulls the forearm up (-z, its long axis pointing down). 1e-9 relative: the
  // joint constraint holds the hanging forearm exactly still, up to round-off.
  CHECK(last.force_N.z() == doctest::Approx(-e.m * kG).epsilon(1e-9));
  CHECK(last.force_N.head<2>().norm() < 1e-9 * e.m * kG);
  CHECK(last.moment_Nm.norm() < 1e-9 * e.m * kG * e.d);
}

TEST_CASE("a forearm held still at an angle: the elbow's moment is the weight times its lever") {
  Elbow e;
  std::array<JointResistance, body::kJointCount> held{};
  JointResistance& elbow = held[body::index_of(Joint::r_elbow)];
  elbow.axes[kFlexion] = {-3, 3, M_PI / 2, 200.0, {}};  // stiff about 90 degrees, well damped
  elbow.damping_Nms_per_rad = 5.0;
  SectionLoad last{};
  BodyState state;
  run(e.model, e.a, e.flexed(M_PI / 2), held, 2.0,
      [&](const std::vector<SectionLoad>& l, const BodyState& s) {
        last = l[1];
        state = s;
      });
  // At rest the load is the weight, upward in W, and the moment that holds it: minus the
  // moment of gravity about the elbow, r x (m g) with r horizontal to the forearm's centre.
  const LinkState& forearm = state.links[1];
  const Eigen::Vector3d elbow_W = forearm.p_WScm_m + forearm.R_WS * e.a.links[1].pivot_in_child_m;
  const Eigen::Vector3d r = forearm.p_WScm_m - elbow_W;
  const Eigen::Vector3d weight_W(0, 0, e.m * kG);
  const Eigen::Vector3d force_W = forearm.R_WS * last.force_N;
  const Eigen::Vector3d moment_W = forearm.R_WS * last.moment_Nm;
  // 1e-6 relative: after 2 s at 5 N m s/rad the residual swing is below 1e-8 rad/s.
  CHECK((force_W + weight_W).norm() < 1e-6 * e.m * kG);
  CHECK((moment_W + r.cross(weight_W)).norm() < 1e-6 * e.m * kG * e.d);
  // Held near horizontal, the lever is nearly the whole distance to the centre of mass.
  CHECK(moment_W.norm() == doctest::Approx(e.m * kG * e.d).epsilon(0.02));
}

TEST_CASE("a forearm swinging through the bottom: the elbow pulls with weight plus m w^2 d") {
  Elbow e;
  // Released from horizontal, at the bottom the forearm has fallen d: w^2 = 2 m g d / I.
  const double w2 = 2 * e.m * kG * e.d / e.inertia_about_elbow;
  const double expected = e.m * (kG + w2 * e.d);
  double previous = M_PI / 2;
  std::optional<SectionLoad> at_bottom;
  run(e.model, e.a, e.flexed(M_PI / 2), e.free, 1.0,
      [&](const std::vector<SectionLoad>& l, const BodyState& s) {
        const double flexion = flexion_rad(s);
        if (!at_bottom && previous > 0 && flexion <= 0) at_bottom = l[1];
        previous = flexion;
      });
  REQUIRE(at_bottom);
  // Along the forearm toward the elbow (-z). Within one step of the bottom the angle is off by
  // w dt < 1e-3 rad, which tilts the load by that much; semi-implicit Euler keeps the energy to
  // 1e-5: 0.2 % bounds both.
  CHECK(-at_bottom->force_N.z() == doctest::Approx(expected).epsilon(2e-3));
  CHECK(std::abs(at_bottom->force_N.x()) < 2e-3 * expected);
  // No joint torque and no drag: the moment about the elbow is zero (only I alpha about it,
  // which vanishes at the bottom, plus the step's offset from it).
  CHECK(at_bottom->moment_Nm.norm() < 2e-3 * expected * e.d);
}

TEST_CASE("a whole body falling freely: no joint carries a load") {
  const body::BodyModel model = test::composite_model("p50");
  const Articulation a = full_body_articulation(model);
  std::array<Eigen::Vector3d, body::kJointCount> angles;
  for (auto& v : angles) v.setZero();
  angles[body::index_of(Joint::r_knee)] = {0.6, 0, 0};
  angles[body::index_of(Joint::l_shoulder)] = {0.9, 0.3, 0};
  double largest = 0;
  run(model, a, initial_pose_from_angles(a, angles, Eigen::Matrix3d::Identity(), {0, 0, 0}), {},
      0.05, [&](const std::vector<SectionLoad>& loads, const BodyState&) {
        for (const SectionLoad& l : loads)
          largest = std::max({largest, l.force_N.norm(), l.moment_Nm.norm()});
      });
  // Every segment falls at g: m a - m g = 0 at every joint, up to round-off of the 80 kg body.
  CHECK(largest < 1e-9 * model.mass_kg * kG);
}

}  // namespace
}  // namespace occsim::engine
