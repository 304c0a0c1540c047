// One segment hanging from a fixed one: the passive pendulum, the joint resistance law and the
// range-of-motion stop, against closed forms.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "engine/joint_angles.h"
#include "engine/joint_axis_inertia.h"
#include "engine/passive_joints.h"
#include "engine/uniform_field.h"
#include "engine/world.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

using body::Joint;

constexpr double kG = 9.80665;
constexpr double kDt = 1e-4;

struct Rig {
  body::BodyModel model = test::composite_model("p50");
  Articulation a = single_joint_articulation(model, Joint::r_elbow);
  const Link& forearm() const { return a.links[1]; }
  // Forearm inertia about the elbow for a swing about the lateral axis y.
  double inertia_about_elbow() const {
    return forearm().principal_inertia_kg_m2.y() +
           forearm().mass_kg * forearm().pivot_in_child_m.squaredNorm();
  }
};

// Runs the rig for duration_s; `observe` sees the state after every step.
void run(Rig& rig, const Eigen::Matrix3d& R_W_upper_arm, const Eigen::Vector3d& elbow_angles,
         const Eigen::Vector3d& gravity, const JointResistance& elbow, double duration_s,
         const std::function<void(const BodyState&)>& observe, double dt = kDt) {
  std::array<Eigen::Vector3d, body::kJointCount> angles;
  for (auto& v : angles) v.setZero();
  angles[body::index_of(Joint::r_elbow)] = elbow_angles;
  World world(rig.model, rig.a, initial_pose_from_angles(rig.a, angles, R_W_upper_arm, {0, 0, 0}),
              dt, true);
  std::array<JointResistance, body::kJointCount> resistance{};
  resistance[body::index_of(Joint::r_elbow)] = elbow;
  const PrescribedMotion no_motion;
  UniformField field(rig.a, gravity, nullptr);
  PassiveJoints joints(rig.a, resistance, no_motion);
  Loads loads = Loads::zero(rig.a.links.size());
  for (long n = 0; n < std::lround(duration_s / dt); ++n) {
    loads.clear();
    field.add_loads(world.state(), loads);
    joints.add_loads(world.state(), loads);
    world.step(loads);
    observe(world.state());
  }
}

double flexion_rad(const BodyState& s) {
  return anatomical_angles_rad(Joint::r_elbow, s.joints[1].R_PC)[kFlexion];
}

TEST_CASE("a passive forearm pendulum swings with the closed-form small-angle period") {
  Rig rig;
  const double m = rig.forearm().mass_kg;
  const double d = rig.forearm().pivot_in_child_m.norm();
  const double period = 2 * M_PI * std::sqrt(rig.inertia_about_elbow() / (m * kG * d));
  test::UpwardCrossings crossings{kDt};
  run(rig, Eigen::Matrix3d::Identity(), {2 * M_PI / 180, 0, 0}, {0, 0, kG}, JointResistance{},
      4 * period, [&](const BodyState& s) { crossings(s.time_s, flexion_rad(s)); });
  REQUIRE(crossings.times.size() >= 3);
  const double measured = crossings.times.back() - crossings.times[crossings.times.size() - 2];
  // 2 degrees of amplitude lengthen the period by theta^2/16 = 8e-5; semi-implicit Euler's
  // period error is (w dt)^2 ~ 1e-6. 2e-4 covers both with margin.
  CHECK(measured == doctest::Approx(period).epsilon(2e-4));
}

TEST_CASE(
    "a forearm scaled in size on its joint's scaled resistance moves as the original does, in "
    "time scaled by its length") {
  // Equal-stress, equal-velocity similarity (scaled_joint_resistance): a segment with mass times
  // m, lengths times L = m^(1/3) (inertia times m L^2), on the resistance scaled by m, stepped at
  // L dt without gravity, follows the original's angles step for step. Elastic, stops (both
  // ends, past M_max), stop damping, viscous damping and friction all take part.
  JointResistance r;
  r.axes[kFlexion] = {-0.5, 0.8, 0.1, 2.0, {StopEnd{0.5, 0.05}, StopEnd{1.0, 0.08}}};
  r.axes[kAbduction] = {-0.2, 0.2, 0, 1.0, {StopEnd{0.2, 0.05}, StopEnd{0.2, 0.05}}};
  r.damping_Nms_per_rad = 0.02;
  r.friction_Nm = 0.05;
  r.stop_max_moment_Nm = 20;
  r.stop_damping_time_s = 0.005;
  const auto history = [&](double mass_ratio) {
    Rig rig;
    const double L = std::cbrt(mass_ratio);
    for (Link& l : rig.a.links) {
      l.mass_kg *= mass_ratio;
      l.principal_inertia_kg_m2 *= mass_ratio * L * L;
      l.pivot_in_parent_m *= L;
      l.pivot_in_child_m *= L;
    }
    std::vector<Eigen::Vector2d> angles;
    run(
        rig, Eigen::Matrix3d::Identity(), {0.95, 0.15, 0}, {0, 0, 0},
        scaled_joint_resistance(r, mass_ratio), 0.4 * L,
        [&](const BodyState& s) {
          angles.push_back(anatomical_angles_rad(Joint::r_elbow, s.joints[1].R_PC).head<2>());
        },
        kDt * L);
    return angles;
  };
  const std::vector<Eigen::Vector2d> original = history(1.0);
  REQUIRE(original.size() == 4000);
  double swept = 0;
  for (std::size_t i = 1; i < original.size(); ++i) swept += (original[i] - original[i - 1]).norm();
  CHECK(swept > 1.0);  // it swings, through its stops
  for (const double mass_ratio : {0.5, 2.0}) {
    CAPTURE(mass_ratio);
    const std::vector<Eigen::Vector2d> scaled = history(mass_ratio);
    REQUIRE(scaled.size() == original.size());
    double most = 0;
    for (std::size_t i = 0; i < original.size(); ++i)
      most = std::max(most, (scaled[i] - original[i]).norm());
    // The same arithmetic on scaled numbers: only rounding differs (1e-16 a step over 4000 steps
    // of a damped motion), far below the 1e-9 rad allowed.
    CHECK(most < 1e-9);
  }
}

TEST_CASE("the joint's elastic and viscous torques follow the configured law") {
  JointResistance r;
  r.axes[kFlexion] = {-3, 3, 0.1, 4.0, {}};  // min, max, neutral, stiffness
  r.damping_Nms_per_rad = 0.5;
  const Eigen::Matrix3d P = anatomical_from_joint_coordinates(Joint::r_elbow);
  // A pure flexion of 0.4 rad at 2 rad/s: torque about flexion = -4 (0.4 - 0.1) - 0.5 * 2.
  const Eigen::Vector3d q = P.transpose() * Eigen::Vector3d(0.4, 0, 0);
  const Eigen::Vector3d omega = P.transpose() * Eigen::Vector3d(2.0, 0, 0);
  const Eigen::Vector3d torque =
      P * resistance_torque_child_Nm(Joint::r_elbow, r, q, joint_velocity_map(q).inverse(), omega);
  CHECK(torque[kFlexion] == doctest::Approx(-4 * 0.3 - 1.0));
  CHECK(std::abs(torque[kAbduction]) + std::abs(torque[kTwist]) < 1e-15);
}

TEST_CASE("a damped elastic joint oscillates with the closed-form frequency and decay") {
  Rig rig;
  JointResistance r;
  const double k = 2.0, c = 0.01;
  r.axes[kFlexion] = {-3, 3, 0, k, {}};
  r.damping_Nms_per_rad = c;
  const double inertia = rig.inertia_about_elbow();
  const double w0 = std::sqrt(k / inertia);
  const double zeta = c / (2 * std::sqrt(k * inertia));
  const double damped_period = 2 * M_PI / (w0 * std::sqrt(1 - zeta * zeta));
  test::UpwardCrossings crossings{kDt};
  std::vector<double> peaks;
  double last = 0, before = 0;
  run(rig, Eigen::Matrix3d::Identity(), {0.2, 0, 0}, {0, 0, 0}, r, 3.2 * damped_period,
      [&](const BodyState& s) {
        const double a = flexion_rad(s);
        crossings(s.time_s, a);
        if (last > before && last > a) peaks.push_back(last);
        before = last;
        last = a;
      });
  REQUIRE(crossings.times.size() >= 2);
  REQUIRE(peaks.size() >= 2);
  // Peak sampling at dt is accurate to (w0 dt)^2 / 2 ~ 1e-6 of the peak; the period to 1e-6.
  CHECK(crossings.times[1] - crossings.times[0] == doctest::Approx(damped_period).epsilon(1e-4));
  CHECK(peaks[1] / peaks[0] == doctest::Approx(std::exp(-zeta * w0 * damped_period)).epsilon(1e-4));
}

TEST_CASE("the elastic joint torque is conservative in three dimensions") {
  // Different stiffness per axis and a large combined deflection: the torque -J_r^-T dV/dphi
  // keeps kinetic plus elastic energy constant; a torque of -K phi alone would not.
  Rig rig;
  JointResistance r;
  r.axes[kFlexion] = {-3, 3, 0, 3.0, {}};
  r.axes[kAbduction] = {-3, 3, 0, 1.0, {}};
  r.axes[kTwist] = {-3, 3, 0, 0.2, {}};
  const auto energy = [&](const BodyState& s) {
    const Eigen::Vector3d a = anatomical_angles_rad(Joint::r_elbow, s.joints[1].R_PC);
    double e = 0;
    for (int i = 0; i < 3; ++i) e += 0.5 * r.axes[i].stiffness_Nm_per_rad * a[i] * a[i];
    const LinkState& f = s.links[1];
    const Eigen::Vector3d w = f.R_WS.transpose() * f.w_WS_rad_s;
    return e + 0.5 * rig.forearm().mass_kg * f.v_WScm_mps.squaredNorm() +
           0.5 * w.dot(rig.forearm().principal_inertia_kg_m2.cwiseProduct(w));
  };
  const auto drift_at = [&](double dt) {
    double e0 = -1, drift = 0;
    run(
        rig, Eigen::Matrix3d::Identity(), {0.9, 0.6, 1.1}, {0, 0, 0}, r, 1.0,
        [&](const BodyState& s) {
          if (e0 < 0) e0 = energy(s);
          drift = std::max(drift, std::abs(energy(s) / e0 - 1));
        },
        dt);
    return drift;
  };
  // Bullet's integrator is first order in dt and not symplectic: the energy error shrinks in
  // proportion to the step. A torque that is not conservative would leave an error that does not
  // vanish with dt; here ten times smaller steps give (nearly) ten times less error.
  const double coarse = drift_at(1e-4);
  const double fine = drift_at(1e-5);
  CHECK(fine < 0.15 * coarse);
  CHECK(fine < 5e-3);
}

TEST_CASE("the elbow's range-of-motion stop holds the forearm against gravity at its limit") {
  Rig rig;
  JointResistance r;
  // No hyperextension, no elastic torque; the default elbow's bony stop.
  r.axes[kFlexion] = {0, 150 * M_PI / 180, 0, 0, {StopEnd{2, 1.7 * M_PI / 180}, StopEnd{}}};
  r.damping_Nms_per_rad = 0.3;
  // Upper arm straight forward: gravity pulls the straight forearm into hyperextension.
  const Eigen::Matrix3d forward = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix();
  double final_flexion = 0;
  run(rig, forward, {0, 0, 0}, {0, 0, kG}, r, 3.0,
      [&](const BodyState& s) { final_flexion = flexion_rad(s); });
  const double e = -final_flexion;
  CHECK(e > 0);
  CHECK(e < 5 * M_PI / 180);
  // At rest the stop torque balances gravity's moment m g d cos(e) about the elbow.
  const double stop = stop_moment_Nm(r.axes[kFlexion].stop[0], r.stop_max_moment_Nm, e);
  const double gravity_moment =
      rig.forearm().mass_kg * kG * rig.forearm().pivot_in_child_m.norm() * std::cos(e);
  // After 3 s (40 damping time constants) the residual motion is far below 0.1 %.
  CHECK(stop == doctest::Approx(gravity_moment).epsilon(1e-3));
}

TEST_CASE("a stop damped beyond what the time step holds is capped and still comes to rest") {
  Rig rig;
  // The elbow's bony stop as above, its tissue damping time four thousand times the default's
  // 5 ms: 20 s. At its rest depth (1 degree in) the stop's stiffness is 2 / g exp(e / g) =
  // 120 N m/rad, 53 more than at the limit, so its damping would be 1050 N m s/rad:
  // c dt / I = 3.8 for the forearm (I about the elbow 0.028 kg m^2), past explicit Euler's limit
  // of 2 (the velocity would flip and grow each step).
  std::array<JointResistance, body::kJointCount> joints{};
  JointResistance& r = joints[body::index_of(Joint::r_elbow)];
  r.axes[kFlexion] = {0, 150 * M_PI / 180, 0, 0, {StopEnd{2, 1.7 * M_PI / 180}, StopEnd{}}};
  r.damping_Nms_per_rad = 0.3;
  r.stop_damping_time_s = 20;
  const double c = stop_damping_Nms_per_rad(r.axes[kFlexion].stop[0], r.stop_max_moment_Nm,
                                            r.stop_damping_time_s, 1 * M_PI / 180);
  CHECK(c * kDt / rig.inertia_about_elbow() > 2);
  const JointResistance capped =
      with_stop_damping_caps(joints, rig.model, kDt)[body::index_of(Joint::r_elbow)];
  CHECK(capped.axes[kFlexion].stop_damping_cap_Nms_per_rad * kDt /
            joint_axis_inertia_kg_m2(rig.model, Joint::r_elbow, kFlexion) ==
        doctest::Approx(1 -
                        0.3 * kDt / joint_axis_inertia_kg_m2(rig.model, Joint::r_elbow, kFlexion)));
  const Eigen::Matrix3d forward = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix();
  double final_flexion = 0, most_out_after_entry = -1;
  bool entered = false;
  run(rig, forward, {0, 0, 0}, {0, 0, kG}, capped, 20.0, [&](const BodyState& s) {
    final_flexion = flexion_rad(s);
    entered = entered || final_flexion < -0.5 * M_PI / 180;
    if (entered) most_out_after_entry = std::max(most_out_after_entry, final_flexion);
  });
  // Capped at about I / dt = 280 N m s/rad, the stop is still overdamped (1 / (2 w dt) = 76 times
  // critically at 1 degree): once half a degree in, the forearm never comes back out of it ...
  CHECK(entered);
  CHECK(most_out_after_entry < 0);
  // ... and creeps to rest where the stop balances gravity, as the lightly damped stop does: after
  // 20 s, 9 of its creep's time constants c / k = 2.3 s, within 1e-3.
  const double e = -final_flexion;
  const double stop = stop_moment_Nm(r.axes[kFlexion].stop[0], r.stop_max_moment_Nm, e);
  const double gravity_moment =
      rig.forearm().mass_kg * kG * rig.forearm().pivot_in_child_m.norm() * std::cos(e);
  CHECK(stop == doctest::Approx(gravity_moment).epsilon(1e-3));
}

TEST_CASE("a stop pressed fast engages without a step: its moment starts from zero at the limit") {
  const StopEnd end{96.0, 10.4 * M_PI / 180};  // the neck's flexion stop (resistance.toml)
  JointResistance r;
  r.axes[kFlexion] = {-1, 1, 0, 0, {end, end}};
  r.stop_max_moment_Nm = 400;
  r.stop_damping_time_s = 0.005;
  // Crossing the limit at 33 rad/s, as the head does in Forman's standard belt. Just inside the
  // range nothing acts; a micro-radian past it the moment is still of the order of the stop's
  // own rise (S' e and its damping, both proportional to e), not the tau S'(0) de/dt = 87 N m
  // that damping on the whole stiffness S'(e) puts there at once.
  const double rate = 33;
  CHECK(anatomical_moment_Nm(r, {1 - 1e-6, 0, 0}, {rate, 0, 0})[kFlexion] == 0);
  const double e = 1e-6;
  const double moment = -anatomical_moment_Nm(r, {1 + e, 0, 0}, {rate, 0, 0})[kFlexion];
  const double S_prime_0 = end.moment_Nm / end.growth_rad;
  CHECK(moment == doctest::Approx(S_prime_0 * e * (1 + 0.005 * rate / end.growth_rad))
                      .epsilon(1e-4));  // to first order in e / g = 5.5e-6
  CHECK(moment < 1e-2);
  CHECK(r.stop_damping_time_s * S_prime_0 * rate == doctest::Approx(87.3).epsilon(1e-3));
  // Past its data the stop is linear, and its damping is tau times what it has gained: k_max -
  // S'(0).
  const double e_max = end.growth_rad * std::log1p(r.stop_max_moment_Nm / end.moment_Nm);
  const double k_max = (r.stop_max_moment_Nm + end.moment_Nm) / end.growth_rad;
  CHECK(stop_damping_Nms_per_rad(end, r.stop_max_moment_Nm, 0.005, e_max + 0.2) ==
        doctest::Approx(0.005 * (k_max - S_prime_0)));
}

TEST_CASE(
    "an end-of-range stop grows exponentially, then linearly past its data, and never pulls") {
  const StopEnd end{2.0, 5 * M_PI / 180};  // M_0 = 2 N m, growth 5 degrees
  const double max_moment = 100;
  // Anderson's form: S(e) = M_0 (exp(e / g) - 1); 10 degrees past: 2 (e^2 - 1).
  CHECK(stop_moment_Nm(end, max_moment, 0) == 0);
  CHECK(stop_moment_Nm(end, max_moment, 10 * M_PI / 180) == doctest::Approx(2 * std::expm1(2.0)));
  // It reaches M_max at e = g ln(1 + M_max / M_0), then rises with the slope it had there.
  const double e_max = end.growth_rad * std::log1p(max_moment / end.moment_Nm);
  const double k_max = (max_moment + end.moment_Nm) / end.growth_rad;
  CHECK(stop_moment_Nm(end, max_moment, e_max) == doctest::Approx(max_moment));
  CHECK(stop_moment_Nm(end, max_moment, e_max + 0.1) == doctest::Approx(max_moment + 0.1 * k_max));
  CHECK(stop_stiffness_Nm_per_rad(end, max_moment, e_max + 1) == doctest::Approx(k_max));
  JointResistance r;
  r.axes[kFlexion] = {-1, 1, 0, 0, {end, end}};
  r.stop_max_moment_Nm = max_moment;
  r.stop_damping_time_s = 0.005;
  const double e = 10 * M_PI / 180;
  const Eigen::Vector3d past(1 + e, 0, 0);
  // Pressed further in at 2 rad/s the tissue adds tau (S'(e) - S'(0)) 2 (Kelvin-Voigt on the
  // stiffness gained past the limit), against the motion: tau S(e) / g 2 in the exponential part.
  const double S = stop_moment_Nm(end, max_moment, e);
  const double viscous = 0.005 * S / end.growth_rad * 2;
  CHECK(anatomical_moment_Nm(r, past, {2, 0, 0})[kFlexion] == doctest::Approx(-(S + viscous)));
  // Leaving fast the viscous part would pull the joint back into the stop: the stop lets go.
  CHECK(anatomical_moment_Nm(r, past, {-200, 0, 0})[kFlexion] == 0);
  // The other end pushes the other way.
  CHECK(anatomical_moment_Nm(r, -past, {0, 0, 0})[kFlexion] == doctest::Approx(S));
}

}  // namespace
}  // namespace occsim::engine
