// A range limit that moves with another axis's angle (joint_resistance.h, coupled ranges): where
// the limit is, the stop it bounds as a potential's gradient, and the shoulder's defaults against
// the AAOS ranges they come from.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/joint_angles.h"
#include "engine/joint_axis_inertia.h"
#include "engine/joint_resistance.h"
#include "scenes/scene_file.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

constexpr double kDeg = M_PI / 180;

// An abduction range [-0.5, 2] rad whose lower limit moves by -1 rad as flexion goes from 0.5
// to 1.5 rad; Anderson-like stops (2 N m, e-fold every 5 degrees), no elastic stiffness.
JointResistance coupled() {
  JointResistance r;
  const StopEnd end{2.0, 5 * kDeg};
  r.axes[kFlexion] = {-3, 3, 0, 0, {}};
  r.axes[kAbduction] = {-0.5, 2, 0, 0, {end, end}};
  r.axes[kAbduction].shift[0] = {kFlexion, 0.5, 1.5, -1.0};
  r.axes[kTwist] = {-3, 3, 0, 0, {}};
  r.stop_max_moment_Nm = 150;
  r.stop_damping_time_s = 0.005;
  return r;
}

TEST_CASE("a range limit that follows another axis moves linearly between two angles, then holds") {
  const AxisResistance ax = coupled().axes[kAbduction];
  const auto at_flexion = [&](double f) { return range_limit(ax, 0, {f, 0, 0}); };
  CHECK(at_flexion(0).limit_rad == -0.5);
  CHECK(at_flexion(0).slope == 0);
  CHECK(at_flexion(1.0).limit_rad == doctest::Approx(-1.0));
  CHECK(at_flexion(1.0).slope == doctest::Approx(-1.0));
  CHECK(at_flexion(2.0).limit_rad == doctest::Approx(-1.5));
  CHECK(at_flexion(2.0).slope == 0);
  // The other end does not move.
  CHECK(range_limit(ax, 1, {1.0, 0, 0}).limit_rad == 2);
}

// Returns the work (J) of the elastic moments (no rates) round the rectangle of flexion f0..f1
// and abduction b0..b1, anticlockwise, by the midpoint rule with n steps an edge; `axes` picks
// which moments do work (1 each).
double loop_work_J(const JointResistance& r, double f0, double f1, double b0, double b1,
                   const Eigen::Vector3d& axes, int n) {
  const Eigen::Vector2d corners[] = {{f0, b0}, {f1, b0}, {f1, b1}, {f0, b1}, {f0, b0}};
  double work = 0;
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d da = (corners[c + 1] - corners[c]) / n;
      const Eigen::Vector2d mid = corners[c] + (i + 0.5) * da;
      const Eigen::Vector3d Q =
          anatomical_moment_Nm(r, {mid.x(), mid.y(), 0}, Eigen::Vector3d::Zero());
      work += axes.x() * Q.x() * da.x() + axes.y() * Q.y() * da.y();
    }
  return work;
}

TEST_CASE("a moving limit's stop is a potential's gradient: no work round a closed path in it") {
  const JointResistance r = coupled();
  // Round flexion 0.3-1.7 and abduction -0.9 to -0.6 rad: in the stop at flexion 0.3 (limit
  // -0.5 rad), out of it at 1.7 (the limit moved down to -1.5), across both kinks of the ramp.
  // 7000 steps an edge put the ramp's kinks (flexion 0.5 and 1.5, where the flexion moment
  // jumps) on step boundaries: the midpoint rule's error then falls as h^2 (2.7e-4 J at 700
  // steps, 2.7e-6 J at 7000).
  const double full = loop_work_J(r, 0.3, 1.7, -0.9, -0.6, {1, 1, 0}, 7000);
  // Without its moment on flexion the stop would give or take energy round the loop.
  const double abduction_only = loop_work_J(r, 0.3, 1.7, -0.9, -0.6, {0, 1, 0}, 7000);
  CHECK(std::abs(abduction_only) > 1.0);
  CHECK(std::abs(full) < 1e-6 * std::abs(abduction_only));
}

TEST_CASE("a moving limit's stop pushes out of the range's corner along both angles") {
  const JointResistance r = coupled();
  // Abduction -1.2 at flexion 1.0: 0.2 rad past the limit (-1.0), where it falls 1 rad per rad.
  const Eigen::Vector3d a(1.0, -1.2, 0);
  const double S = stop_moment_Nm(r.axes[kAbduction].stop[0], r.stop_max_moment_Nm, 0.2);
  const Eigen::Vector3d Q = anatomical_moment_Nm(r, a, Eigen::Vector3d::Zero());
  // Q = -S grad e, e = L(flexion) - abduction: +S on abduction, -S L' = +S on flexion.
  CHECK(Q[kAbduction] == doctest::Approx(S));
  CHECK(Q[kFlexion] == doctest::Approx(S));
  CHECK(Q[kTwist] == 0);
  // Its tissue damping works against the motion into the stop, whichever angle makes it.
  for (const Eigen::Vector3d& rate :
       {Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d(0, -2, 0), Eigen::Vector3d(1, -1, 0),
        Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
    CAPTURE(rate.transpose());
    const Eigen::Vector3d viscous = anatomical_moment_Nm(r, a, rate) - Q;
    CHECK(viscous.dot(rate) <= 1e-12);
    // And it never pulls into the stop.
    CHECK(anatomical_moment_Nm(r, a, rate)[kAbduction] >= 0);
  }
}

// Returns the right or left shoulder's child-to-parent rotation that swings the upper arm's
// axis (z, hanging) straight to `a` (upper torso frame: x forward, y right, z down), no twist.
Eigen::Matrix3d swung_to(const Eigen::Vector3d& a) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), a).toRotationMatrix();
}

TEST_CASE("the shoulder's adduction limit is AAOS's: 30 at the side, 45 degrees across the front") {
  // Horizontal flexion 135 degrees from 90 of abduction puts the arm 45 degrees across the
  // front; an arm so far across at any elevation from 30 degrees below the horizontal to 60
  // above lies on the limit, and 5 degrees further across lies past it.
  for (const body::Joint j : {body::Joint::r_shoulder, body::Joint::l_shoulder}) {
    const JointResistance& r = scenes::default_joint_resistance()[body::index_of(j)];
    const double side = j == body::Joint::r_shoulder ? -1 : 1;  // toward the other side: -y
    for (double elevation_deg = -30; elevation_deg <= 60; elevation_deg += 15) {
      CAPTURE(elevation_deg);
      const auto arm = [&](double across_deg) {
        const double e = elevation_deg * kDeg, c = across_deg * kDeg;
        return anatomical_angles_rad(j, swung_to({std::cos(e) * std::cos(c),
                                                  side * std::cos(e) * std::sin(c), -std::sin(e)}));
      };
      const Eigen::Vector3d on = arm(45);
      // Equal by the geometry: the tolerances leave room for the rotation's round-off only.
      CHECK(-on[kAbduction] == doctest::Approx(on[kFlexion]).epsilon(1e-12));
      CHECK(on[kAbduction] - range_limit(r.axes[kAbduction], 0, on).limit_rad ==
            doctest::Approx(0).epsilon(1e-9).scale(1));
      const Eigen::Vector3d past = arm(50);
      CHECK(past[kAbduction] < range_limit(r.axes[kAbduction], 0, past).limit_rad);
    }
    // At the side, hanging 30 degrees toward the midline in the frontal plane: on the limit.
    const Eigen::Vector3d hanging =
        anatomical_angles_rad(j, swung_to({0, side * std::sin(30 * kDeg), std::cos(30 * kDeg)}));
    CHECK(hanging[kAbduction] == doctest::Approx(-30 * kDeg));
    CHECK(range_limit(r.axes[kAbduction], 0, hanging).limit_rad == doctest::Approx(-30 * kDeg));
  }
}

TEST_CASE("a moving limit's stop is held to the explicit step by the inertias of both its axes") {
  // The shoulder's adduction limit falls 1 degree per degree of flexion: its stop pushes both
  // angles alike, so an explicit step sees 1 / I_abduction + 1 / I_flexion.
  const body::BodyModel model = test::composite_model("p50");
  const body::Joint j = body::Joint::r_shoulder;
  const JointResistance& r = scenes::default_joint_resistance()[body::index_of(j)];
  const double I_abduction = joint_axis_inertia_kg_m2(model, j, kAbduction);
  const double I_flexion = joint_axis_inertia_kg_m2(model, j, kFlexion);
  CHECK(stop_inertia_kg_m2(model, j, r, kAbduction, 0) ==
        doctest::Approx(1 / (1 / I_abduction + 1 / I_flexion)));
  CHECK(stop_inertia_kg_m2(model, j, r, kAbduction, 1) == I_abduction);
  CHECK(stop_inertia_kg_m2(model, j, r, kFlexion, 0) == I_flexion);
  // The axis's stop damping is capped by the lesser: c dt / I <= 1 with the joint's damping.
  const double dt = 1e-4;
  const auto capped = with_stop_damping_caps(scenes::default_joint_resistance(), model, dt);
  CHECK(
      capped[body::index_of(j)].axes[kAbduction].stop_damping_cap_Nms_per_rad ==
      doctest::Approx(stop_inertia_kg_m2(model, j, r, kAbduction, 0) / dt - r.damping_Nms_per_rad));
}

}  // namespace
}  // namespace occsim::engine
