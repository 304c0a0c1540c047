// A pendulum impactor against closed forms: on an immovable chest it is a mass on the tissue's
// spring (peak deflection, contact time, the rebound the hysteresis leaves), on a free body the
// pair's momentum is conserved and an elastic impact of equal masses exchanges their velocities.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "restraints/impactor.h"

namespace occsim::restraints {
namespace {

constexpr double kStep_s = 1e-4;  // the body's step in the crash scenes

// One struck link at the origin, at rest, its frame the world's.
engine::BodyState struck_body() {
  engine::BodyState s;
  s.links.push_back({Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                     Eigen::Vector3d::Zero()});
  s.joints.resize(1);
  return s;
}

// A 23.5 kg impactor at 4.3 m/s (Haffner's) travelling along -x onto the surface point 0.1 m in
// front of the link's centre, through a linear tissue of stiffness k with unloading ratio r.
ImpactorSpec linear_impactor(double k_N_per_m, double r) {
  ImpactorSpec spec;
  spec.link = 0;
  spec.p_S_m = {0.1, 0, 0};
  spec.axis_W = -Eigen::Vector3d::UnitX();
  spec.time_step_s = kStep_s;
  spec.tissue.deflection_m = {0.01};
  spec.tissue.force_N = {0.01 * k_N_per_m};
  spec.tissue.unloading_ratio = r;
  spec.tissue.damping_Ns_per_m = 0;
  return spec;
}

struct Impact {
  double peak_deflection_m = 0;
  double contact_s = 0;        // while the force is positive
  double final_speed_mps = 0;  // the impactor's, along its axis
};

// Returns the impactor's loads on the body at step i; raises peak_m to the deflection there.
engine::Loads strike_step(Impactor& impactor, engine::BodyState& body, int i, double& peak_m) {
  body.time_s = i * kStep_s;
  engine::Loads loads = engine::Loads::zero(1);
  impactor.add_loads(body, loads);
  std::vector<double> channels;
  impactor.channel_values(channels);
  peak_m = std::max(peak_m, 1e-3 * channels[1]);
  return loads;
}

// Strikes the immovable link until the impactor has left it.
Impact strike_immovable(const ImpactorSpec& spec) {
  Impactor impactor(spec);
  engine::BodyState body = struck_body();
  Impact out;
  for (int i = 0; i < 20000; ++i) {
    strike_step(impactor, body, i, out.peak_deflection_m);
    if (impactor.force_N() > 0) out.contact_s += kStep_s;
    if (impactor.speed_mps() < 0 && impactor.force_N() == 0) break;
  }
  out.final_speed_mps = impactor.speed_mps();
  return out;
}

TEST_CASE("on an immovable chest an elastic tissue returns the impactor at its speed") {
  const double k = 1e5, m = 23.5, v0 = 4.3;
  const double omega = std::sqrt(k / m);
  const Impact hit = strike_immovable(linear_impactor(k, 1));
  // Semi-implicit Euler conserves a linear oscillator's modified energy, whose O(omega dt)
  // correction is proportional to x v: it vanishes at the peak (v = 0) and at contact (x = 0), so
  // both come out within (omega dt)^2 = 4e-5 of the exact. The contact time is resolved to a
  // step (0.2 % of 48 ms).
  CHECK(hit.peak_deflection_m == doctest::Approx(v0 / omega).epsilon(1e-4));
  CHECK(hit.contact_s == doctest::Approx(M_PI / omega).epsilon(3e-3));
  CHECK(hit.final_speed_mps == doctest::Approx(-v0).epsilon(1e-4));
}

TEST_CASE("a hysteretic tissue returns 1/r of the impact's energy: rebound at v0 / sqrt(r)") {
  const double k = 1e5, m = 23.5, v0 = 4.3;
  const Impact hit = strike_immovable(linear_impactor(k, 3));
  // Loading is the elastic case's; unloading along the r-times steeper line gives back
  // F_max^2 / (2 r k) of the m v0^2 / 2 taken (the integration's tolerance as above; the kink
  // at the peak costs less than a step's travel there, at v near 0).
  CHECK(hit.peak_deflection_m == doctest::Approx(v0 * std::sqrt(m / k)).epsilon(1e-4));
  CHECK(hit.final_speed_mps == doctest::Approx(-v0 / std::sqrt(3.0)).epsilon(1e-4));
}

TEST_CASE("striking a free body of equal mass conserves momentum and exchanges velocities") {
  const double k = 1e5, m = 23.5, v0 = 4.3, M = 23.5;
  Impactor impactor(linear_impactor(k, 1));
  engine::BodyState body = struck_body();
  double peak_m = 0;
  for (int i = 0; i < 2000; ++i) {
    const engine::Loads loads = strike_step(impactor, body, i, peak_m);
    // The impactor's velocity is of this instant; the body's too, before the step below. The
    // pair's momentum along -x stays m v0 to rounding: both take the same impulse each step.
    CHECK(m * impactor.speed_mps() - M * body.links[0].v_WScm_mps.x() ==
          doctest::Approx(m * v0).epsilon(1e-12));
    // The force's line passes through the body's centre: no moment.
    CHECK(loads.torque_W_Nm[0].norm() == 0);
    // The body's step, semi-implicit like Bullet's.
    body.links[0].v_WScm_mps += loads.force_W_N[0] / M * kStep_s;
    body.links[0].p_WScm_m += body.links[0].v_WScm_mps * kStep_s;
  }
  // Two masses on a spring: the reduced mass mu = m M / (m + M) compresses it by v0 sqrt(mu/k);
  // equal masses swap velocities (the integration's tolerance as above: omega is now
  // sqrt(k / mu), omega dt = 0.009, (omega dt)^2 = 8.5e-5).
  CHECK(peak_m == doctest::Approx(v0 * std::sqrt(m * M / (m + M) / k)).epsilon(2e-4));
  CHECK(std::abs(impactor.speed_mps()) < 2e-4 * v0);
  CHECK(-body.links[0].v_WScm_mps.x() == doctest::Approx(v0).epsilon(2e-4));
}

TEST_CASE("an off-centre strike turns the body by the force's moment about its centre") {
  ImpactorSpec spec = linear_impactor(1e5, 1);
  spec.p_S_m = {0.1, 0.05, -0.2};
  Impactor impactor(spec);
  engine::BodyState body = struck_body();
  body.links[0].v_WScm_mps = {1, 0, 0};  // the body meets the impactor: deflection at once
  for (int i = 0; i < 3; ++i) {
    body.time_s = i * kStep_s;
    engine::Loads loads = engine::Loads::zero(1);
    impactor.add_loads(body, loads);
    body.links[0].p_WScm_m += body.links[0].v_WScm_mps * kStep_s;
    CHECK(loads.torque_W_Nm[0].isApprox(spec.p_S_m.cross(loads.force_W_N[0]), 1e-12));
    if (i > 0) CHECK(loads.force_W_N[0].x() < 0);
  }
}

TEST_CASE("during settling the impactor waits clear of the body") {
  Impactor impactor(linear_impactor(1e5, 1));
  engine::BodyState body = struck_body();
  body.time_s = -0.5;
  body.links[0].p_WScm_m = {0.05, 0, 0};  // wherever the body settles
  engine::Loads loads = engine::Loads::zero(1);
  impactor.add_loads(body, loads);
  CHECK(loads.force_W_N[0].norm() == 0);
  std::vector<double> channels;
  impactor.channel_values(channels);
  CHECK(channels == std::vector<double>{0, 0, 0, 0});
  // It starts at the struck point where settling left it, touching, at its speed.
  body.time_s = 0;
  impactor.add_loads(body, loads);
  CHECK(impactor.speed_mps() == 4.3);
  CHECK(impactor.force_N() == 0);
}

}  // namespace
}  // namespace occsim::restraints
