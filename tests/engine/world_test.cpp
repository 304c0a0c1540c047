// The btMultiBody built from a body model: initial pose, hinge continuity, loads per step.
#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include "body/named_postures.h"
#include "body/whole_body.h"
#include "engine/joint_angles.h"
#include "engine/world.h"
#include "scenes/assembly.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

// Returns the initial pose of a named posture through the scene path: posture -> anatomical
// angles -> joint rotations.
InitialPose posture_pose(const body::BodyModel& model, const Articulation& a,
                         const std::string& posture, const Eigen::Matrix3d& R_WB,
                         const Eigen::Vector3d& p_W_base) {
  scenes::OccupantSpec occupant;
  occupant.posture = posture;
  return initial_pose_from_angles(a, scenes::initial_joint_angles_rad(model, occupant), R_WB,
                                  p_W_base);
}

// Orientation of B in W for these tests: an arbitrary rotation so that no axis is special.
Eigen::Matrix3d some_rotation() {
  return (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Composing rotations and a tree walk costs a few ulps per link; 1e-12 is far below any
// physical resolution and far above round-off.
constexpr double kKinematicsTolerance = 1e-12;

TEST_CASE("initial pose puts every segment's long axis and centre of mass where Hanavan does") {
  const body::BodyModel model = test::composite_model("p50");
  // Position 19 moves arms and legs away from the reference, with the feet at right angles to
  // the shanks (the articulated chain then matches Hanavan's placement exactly).
  const body::Posture posture = body::guide_posture(19);
  const body::BodyPose pose = body::hanavan_pose(model, posture);
  const Articulation a = full_body_articulation(model);
  const Eigen::Matrix3d R_WB = some_rotation();
  const Eigen::Vector3d p_W_base(0.4, -0.2, 1.5);
  World world(model, a, posture_pose(model, a, "guide_19", R_WB, p_W_base), 1e-4, true);
  const BodyState& s = world.state();
  const Eigen::Vector3d p_B_base = pose[body::index_of(body::Segment::lower_torso)].p_BScm_m;
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const body::SegmentPose& expected = pose[body::index_of(a.links[k].segment)];
    CAPTURE(body::name_of(a.links[k].segment));
    // Hanavan's limbs are solids of revolution: only their long axes (z) are placed by a
    // posture, and occsim reaches them without twist.
    CHECK((s.links[k].R_WS.col(2) - R_WB * expected.R_BS.col(2)).norm() < kKinematicsTolerance);
    const Eigen::Vector3d p_expected = p_W_base + R_WB * (expected.p_BScm_m - p_B_base);
    if (a.links[k].segment != body::Segment::r_foot && a.links[k].segment != body::Segment::l_foot)
      CHECK((s.links[k].p_WScm_m - p_expected).norm() < kKinematicsTolerance);
  }
}

TEST_CASE("the joint centre seen from the parent and from the child coincide") {
  const body::BodyModel model = test::composite_model("p95");
  const Articulation a = full_body_articulation(model);
  World world(model, a, posture_pose(model, a, "guide_25", some_rotation(), {0, 0, 0}), 1e-4,
              false);
  const BodyState& s = world.state();
  for (std::size_t k = 1; k < a.links.size(); ++k) {
    const Link& l = a.links[k];
    const LinkState& parent = s.links[l.parent];
    const LinkState& child = s.links[k];
    CAPTURE(body::name_of(*l.joint));
    CHECK((parent.p_WScm_m + parent.R_WS * l.pivot_in_parent_m -
           (child.p_WScm_m + child.R_WS * l.pivot_in_child_m))
              .norm() < kKinematicsTolerance);
  }
}

TEST_CASE("a force applied for one step changes the momentum by force times step only once") {
  const body::BodyModel model = test::composite_model("p50");
  const Articulation a = full_body_articulation(model);
  World world(model, a, posture_pose(model, a, "guide_1", Eigen::Matrix3d::Identity(), {0, 0, 0}),
              1e-3, false);
  const auto momentum = [&] {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < a.links.size(); ++k)
      p += a.links[k].mass_kg * world.state().links[k].v_WScm_mps;
    return p;
  };
  Loads loads = Loads::zero(a.links.size());
  loads.force_W_N[0] = Eigen::Vector3d(100, 0, 0);
  world.step(loads);
  // Impulse 100 N x 1 ms = 0.1 N s. Bullet integrates positions with the new velocities
  // (semi-implicit Euler), and the link velocities are then read at the moved configuration:
  // an O(dt) mismatch of about 1e-6 of the momentum, far below a second impulse (100 %).
  const double tolerance_Ns = 1e-6 * 0.1 * 2;
  CHECK((momentum() - Eigen::Vector3d(0.1, 0, 0)).norm() < tolerance_Ns);
  loads.clear();
  for (int i = 0; i < 10; ++i) world.step(loads);
  // Free steps keep it to the same order; a force left applied would add 0.1 N s per step.
  CHECK((momentum() - Eigen::Vector3d(0.1, 0, 0)).norm() < 10 * tolerance_Ns);
}

TEST_CASE("a world restored from a snapshot keeps each joint angle's branch, bit for bit") {
  // Joint angles continue past a half turn on the branch a run reached (World::refresh_state):
  // the same rotation read on another branch (the twist a turn on, the swing the other way
  // round) must come back from a snapshot exactly as stored, with its own rates' map.
  const body::BodyModel model = test::composite_model("p50");
  const Articulation a = full_body_articulation(model);
  const InitialPose pose =
      posture_pose(model, a, "guide_1", Eigen::Matrix3d::Identity(), {0, 0, 0});
  World world(model, a, pose, 1e-3, false);
  WorldSnapshot snapshot = world.snapshot();
  for (std::size_t k = 1; k < a.links.size(); ++k) {
    Eigen::Vector3d& q = snapshot.angles_rad[k];
    const double swing = q.head<2>().norm();
    if (swing > 0) q.head<2>() = q.head<2>() - (2 * M_PI / swing) * q.head<2>();
    q.z() += 2 * M_PI;
  }
  World restored(model, a, pose, 1e-3, false);
  restored.restore(snapshot, 0);
  for (std::size_t k = 1; k < a.links.size(); ++k) {
    const JointState& j = restored.state().joints[k];
    CAPTURE(k);
    CHECK(j.q_rad == snapshot.angles_rad[k]);
    // The map's round-off: the cosines read off R_PC against those of the angles (1e-12).
    CHECK((j.q_rate_from_w - joint_velocity_map(j.q_rad).inverse()).norm() < 1e-12);
  }
}

}  // namespace
}  // namespace occsim::engine
