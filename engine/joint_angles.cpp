#include "engine/joint_angles.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "engine/so3.h"

namespace occsim::engine {
namespace {

using body::Joint;

constexpr std::array<const char*, 3> kAxisNames = {"flexion", "abduction", "twist"};

// Which joint coordinate (0 = swing about x, 1 = swing about y of the zero-pose child frame,
// 2 = twist about its z) carries each anatomical angle, and with which sign.
struct AxisMap {
  int component;
  double sign;
};
using JointAxes = std::array<AxisMap, 3>;  // flexion, abduction, twist

// In the zero pose every segment frame but the foot's is parallel to B (x forward, y right,
// z down), so flexion is about y, abduction about x and twist about z. Bending forward tips the
// top (-z end) of the torso or head forward: negative about y. Right-side limbs abduct by
// swinging the distal end to +y (negative about x) and rotate externally by turning the front
// to +y (positive about z); the knee flexes by swinging the heel back (negative about y).
// Left joints mirror the right: rotations about x and z change sign.
constexpr JointAxes kMidline = {{{1, -1}, {0, +1}, {2, +1}}};
constexpr JointAxes kRightLimb = {{{1, +1}, {0, -1}, {2, +1}}};
constexpr JointAxes kLeftLimb = {{{1, +1}, {0, +1}, {2, -1}}};
constexpr JointAxes kRightKnee = {{{1, -1}, {0, -1}, {2, +1}}};
constexpr JointAxes kLeftKnee = {{{1, -1}, {0, +1}, {2, -1}}};
// The standing foot frame (Hanavan's, both sides alike) has x to the left, y up (toward the
// ankle) and z forward. Dorsiflexion lifts the toes: negative about x. Toes out is negative
// about y on the right, positive on the left; inversion turns the sole medially: positive about
// z on the right, negative on the left.
constexpr JointAxes kRightAnkle = {{{0, -1}, {1, -1}, {2, +1}}};
constexpr JointAxes kLeftAnkle = {{{0, -1}, {1, +1}, {2, -1}}};

const JointAxes& axes_of(Joint j) {
  switch (j) {
    case Joint::lumbar:
    case Joint::thoracolumbar:
    case Joint::neck:
    case Joint::upper_neck:
      return kMidline;
    case Joint::r_knee:
      return kRightKnee;
    case Joint::l_knee:
      return kLeftKnee;
    case Joint::r_ankle:
      return kRightAnkle;
    case Joint::l_ankle:
      return kLeftAnkle;
    case Joint::l_shoulder:
    case Joint::l_elbow:
    case Joint::l_wrist:
    case Joint::l_hip:
      return kLeftLimb;
    default:
      return kRightLimb;
  }
}

bool is_ankle(Joint j) { return j == Joint::r_ankle || j == Joint::l_ankle; }

// Below this cosine of the swing (about 154 degrees) 1 / (1 + cos) loses digits: the swing's
// rotation is made from its angle instead.
constexpr double kSwingClosedFormMinCos = -0.9;

}  // namespace

const char* anatomical_axis_name(int axis) { return kAxisNames[axis]; }

Eigen::Matrix3d zero_rotation(Joint j) {
  // Hanavan's reference foot hangs along the shank with its frame parallel to the shank's; the
  // standing foot points forward with y up: columns are its x (left), y (up), z (forward) in the
  // shank frame.
  if (!is_ankle(j)) return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return R;
}

Eigen::Matrix3d anatomical_from_joint_coordinates(Joint j) {
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  const JointAxes& axes = axes_of(j);
  for (int i = 0; i < 3; ++i) P(i, axes[i].component) = axes[i].sign;
  return P;
}

JointCoordinates joint_coordinates(const Eigen::Matrix3d& R) {
  // The swing takes z to the child's axis a = R z along the great circle: about z x a.
  // (a is a unit vector: its planar part needs none of hypot's care against overflow.)
  const Eigen::Vector3d a = R.col(2);
  const double planar = std::sqrt(a.x() * a.x() + a.y() * a.y());
  const double angle = std::atan2(planar, a.z());
  JointCoordinates c;
  if (planar > 0) c.q_rad.head<2>() = angle / planar * Eigen::Vector2d(-a.y(), a.x());
  c.cos_swing = a.z();  // a is a unit vector: cos and sin of the swing's angle
  c.sin_swing = planar;
  // The twist about z is what the swing leaves of R: Rz(t) = S^T R, S = exp(swing^). Short of
  // a half turn S is the rotation taking z to a, S = I + [m] + [m]^2 / (1 + a_z) with m = z x a
  // (Rodrigues' formula with sin = |m| and 1 - cos = |m|^2 / (1 + cos)): no trigonometry.
  Eigen::Matrix3d S;
  if (a.z() > kSwingClosedFormMinCos) {
    const Eigen::Matrix3d m = skew(Eigen::Vector3d(-a.y(), a.x(), 0));
    S = Eigen::Matrix3d::Identity() + m + m * m / (1 + a.z());
  } else {
    S = rotation_from_vector(c.q_rad);
  }
  const Eigen::Vector3d x_twisted = S.transpose() * R.col(0);  // Rz(t) e_x
  c.q_rad.z() = std::atan2(x_twisted.y(), x_twisted.x());
  c.cos_twist = x_twisted.x();  // a unit vector in the x-y plane: (cos t, sin t)
  c.sin_twist = x_twisted.y();
  return c;
}

JointCoordinates joint_coordinates_at(const Eigen::Vector3d& q_rad) {
  const double swing = q_rad.head<2>().norm();
  return {q_rad, std::cos(swing), std::sin(swing), std::cos(q_rad.z()), std::sin(q_rad.z())};
}

Eigen::Vector3d joint_coordinates_rad(const Eigen::Matrix3d& R) {
  return joint_coordinates(R).q_rad;
}

Eigen::Matrix3d rotation_from_joint_coordinates(const Eigen::Vector3d& q_rad) {
  return rotation_from_vector(Eigen::Vector3d(q_rad.x(), q_rad.y(), 0)) *
         Eigen::AngleAxisd(q_rad.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Matrix3d joint_velocity_map(const JointCoordinates& c) {
  // R = exp(s) Rz(t): omega = Rz(t)^T J_r(s) ds/dt + z dt/dt, in the child frame.
  Eigen::Matrix3d Rz_inverse;
  Rz_inverse << c.cos_twist, c.sin_twist, 0, -c.sin_twist, c.cos_twist, 0, 0, 0, 1;
  const Eigen::Vector3d s(c.q_rad.x(), c.q_rad.y(), 0);
  const Eigen::Matrix3d J = Rz_inverse * right_jacobian(s, c.cos_swing, c.sin_swing);
  Eigen::Matrix3d M;
  M << J.col(0), J.col(1), Eigen::Vector3d::UnitZ();
  return M;
}

Eigen::Matrix3d joint_velocity_map(const Eigen::Vector3d& q_rad) {
  return joint_velocity_map(joint_coordinates_at(q_rad));
}

Eigen::Vector3d anatomical_angles_rad(Joint j, const Eigen::Matrix3d& R_PC) {
  return anatomical_from_joint_coordinates(j) *
         joint_coordinates_rad(zero_rotation(j).transpose() * R_PC);
}

Eigen::Matrix3d relative_rotation(Joint j, const Eigen::Vector3d& angles_rad) {
  return zero_rotation(j) * rotation_from_joint_coordinates(
                                anatomical_from_joint_coordinates(j).transpose() * angles_rad);
}

}  // namespace occsim::engine
