// Anatomical joint angles: signs, mirror symmetry and the ankle's zero.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/joint_angles.h"

namespace occsim::engine {
namespace {

using body::Joint;

// Returns the child's long axis (its z) in the parent frame for these anatomical angles (deg).
Eigen::Vector3d long_axis(Joint j, double flexion, double abduction, double twist) {
  const double d = M_PI / 180;
  return relative_rotation(j, Eigen::Vector3d(flexion * d, abduction * d, twist * d)).col(2);
}

// Exact rotations of unit vectors: only round-off.
constexpr double kTolerance = 1e-12;

TEST_CASE("flexion swings hips and shoulders forward and knees backward") {
  CHECK((long_axis(Joint::r_hip, 90, 0, 0) - Eigen::Vector3d(1, 0, 0)).norm() < kTolerance);
  CHECK((long_axis(Joint::l_shoulder, 90, 0, 0) - Eigen::Vector3d(1, 0, 0)).norm() < kTolerance);
  CHECK((long_axis(Joint::r_knee, 90, 0, 0) - Eigen::Vector3d(-1, 0, 0)).norm() < kTolerance);
  CHECK((long_axis(Joint::r_elbow, 90, 0, 0) - Eigen::Vector3d(1, 0, 0)).norm() < kTolerance);
}

TEST_CASE("abduction swings a limb away from the midline on both sides") {
  CHECK((long_axis(Joint::r_shoulder, 0, 90, 0) - Eigen::Vector3d(0, 1, 0)).norm() < kTolerance);
  CHECK((long_axis(Joint::l_shoulder, 0, 90, 0) - Eigen::Vector3d(0, -1, 0)).norm() < kTolerance);
  CHECK((long_axis(Joint::r_hip, 0, 30, 0).y()) > 0);
  CHECK((long_axis(Joint::l_hip, 0, 30, 0).y()) < 0);
}

TEST_CASE("trunk and neck flexion bend the upper body forward, abduction bends it right") {
  // The head and upper torso lie above their joint: their top is the -z end.
  CHECK((-long_axis(Joint::neck, 30, 0, 0)).x() > 0);
  CHECK((-long_axis(Joint::lumbar, 0, 30, 0)).y() > 0);
}

TEST_CASE("left joints mirror right ones in the sagittal plane") {
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
  const Eigen::Vector3d angles(0.4, -0.3, 0.7);
  const std::pair<Joint, Joint> pairs[] = {{Joint::r_shoulder, Joint::l_shoulder},
                                           {Joint::r_elbow, Joint::l_elbow},
                                           {Joint::r_wrist, Joint::l_wrist},
                                           {Joint::r_hip, Joint::l_hip},
                                           {Joint::r_knee, Joint::l_knee}};
  for (const auto& [right_in_pair, left] : pairs) {
    const Joint right = right_in_pair;  // a named variable: CAPTURE cannot take a binding
    CAPTURE(body::name_of(right));
    const Eigen::Matrix3d R = relative_rotation(right, angles);
    CHECK((mirror * R * mirror - relative_rotation(left, angles)).norm() < kTolerance);
  }
}

TEST_CASE(
    "the ankle's zero points the foot forward with its frame y up, dorsiflexion lifts the toes") {
  const Eigen::Matrix3d R0 = zero_rotation(Joint::r_ankle);
  CHECK((R0.col(2) - Eigen::Vector3d(1, 0, 0)).norm() < kTolerance);
  CHECK((R0.col(1) - Eigen::Vector3d(0, 0, -1)).norm() < kTolerance);
  CHECK(long_axis(Joint::r_ankle, 20, 0, 0).z() < 0);  // toes up (-z)
  CHECK(long_axis(Joint::l_ankle, 20, 0, 0).z() < 0);
  CHECK(long_axis(Joint::r_ankle, 0, 10, 0).y() > 0);  // toes out, to the right
  CHECK(long_axis(Joint::l_ankle, 0, 10, 0).y() < 0);
}

TEST_CASE("anatomical angles read back the angles a rotation was made from") {
  const Eigen::Vector3d angles(1.2, -0.4, 0.3);
  for (Joint j : body::all_joints()) {
    CAPTURE(body::name_of(j));
    CHECK((anatomical_angles_rad(j, relative_rotation(j, angles)) - angles).norm() < 1e-9);
  }
}

}  // namespace
}  // namespace occsim::engine
