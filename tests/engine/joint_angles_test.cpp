// Anatomical joint angles: signs, mirror symmetry, the ankle's zero, and the swing-twist
// coordinates they are made of.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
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

TEST_CASE("a flexed joint that turns about its own axis keeps its flexion and gains only twist") {
  // The head flexed 75 degrees, then turned 40 degrees about its own long axis: a rotation-vector
  // decomposition would report about 26 degrees of abduction here (half the product of the two).
  const double d = M_PI / 180;
  const Eigen::Matrix3d flexed = relative_rotation(Joint::neck, Eigen::Vector3d(75 * d, 0, 0));
  const Eigen::Matrix3d turned =
      flexed * Eigen::AngleAxisd(40 * d, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d a = anatomical_angles_rad(Joint::neck, turned) / d;
  CHECK(a[kFlexion] == doctest::Approx(75));
  CHECK(std::abs(a[kAbduction]) < 1e-9);
  CHECK(std::abs(a[kTwist]) == doctest::Approx(40));
  // The swing alone sets where the head's axis points: the twist leaves it where it was.
  CHECK((turned.col(2) - flexed.col(2)).norm() < kTolerance);
}

TEST_CASE("the joint velocity map turns coordinate rates into the relative angular velocity") {
  const Eigen::Vector3d samples[] = {{0.3, -0.2, 0.5}, {1.4, 0.6, -2.0}, {-2.5, 0.4, 3.0}};
  const Eigen::Vector3d rate(0.7, -0.4, 0.2);
  const double h = 1e-6;
  for (const Eigen::Vector3d& q : samples) {
    CAPTURE(q.transpose());
    const Eigen::Matrix3d dR = (rotation_from_joint_coordinates(q + h * rate) -
                                rotation_from_joint_coordinates(q - h * rate)) /
                               (2 * h);
    const Eigen::Matrix3d omega_hat = rotation_from_joint_coordinates(q).transpose() * dR;
    const Eigen::Vector3d omega(omega_hat(2, 1), omega_hat(0, 2), omega_hat(1, 0));
    // Central differences with h = 1e-6: truncation h^2 ~ 1e-12, round-off 1e-16 / h ~ 1e-10.
    CHECK((joint_velocity_map(q) * rate - omega).norm() < 1e-8);
    // Coordinates read back from the rotation they make (swings below 180 degrees).
    CHECK((joint_coordinates_rad(rotation_from_joint_coordinates(q)) - q).norm() < 1e-9);
  }
}

TEST_CASE("joint coordinates read back from swings of every size short of a half turn") {
  // Below a swing of about 154 degrees the twist is found without trigonometry, above it from the
  // swing's angle: both must give back the coordinates, also across that limit. The tolerance
  // is the closed form's round-off, 1e-16 / (1 + cos(179 deg)) ~ 1e-12, with margin.
  for (double swing_deg = 0; swing_deg < 179.5; swing_deg += 0.5)
    for (const double direction : {0.3, 2.0, -2.6})
      for (const double twist : {-3.0, -0.4, 0.0, 1.1, 3.1}) {
        const double s = swing_deg * M_PI / 180;
        const Eigen::Vector3d q(s * std::cos(direction), s * std::sin(direction), twist);
        CAPTURE(q.transpose());
        CHECK((joint_coordinates_rad(rotation_from_joint_coordinates(q)) - q).norm() < 1e-9);
      }
}

TEST_CASE("the velocity map made from a rotation's own cosines equals the one from its angles") {
  // joint_coordinates(R) hands the velocity map the cosines and sines it read off R (no
  // trigonometry); they are those of q's angles to round-off (1e-15, with margin).
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(1.4, 0.6, -2),
                                   Eigen::Vector3d(-2.5, 0.4, 3), Eigen::Vector3d(2e-5, 0, 0.1)}) {
    CAPTURE(q.transpose());
    const JointCoordinates c = joint_coordinates(rotation_from_joint_coordinates(q));
    CHECK((joint_velocity_map(c) - joint_velocity_map(q)).norm() < 1e-12);
  }
}

}  // namespace
}  // namespace occsim::engine
