#include "engine/so3.h"

#include <Eigen/Geometry>
#include <cmath>

namespace occsim::engine {
namespace {

// Below this angle the closed forms lose digits to cancellation and their Taylor series
// (exact to O(theta^4)) are used instead.
constexpr double kSmallAngleRad = 1e-4;

}  // namespace

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d& phi_rad) {
  const double theta = phi_rad.norm();
  if (theta < kSmallAngleRad) {
    const Eigen::Matrix3d k = skew(phi_rad);
    return Eigen::Matrix3d::Identity() + k + 0.5 * k * k;
  }
  return Eigen::AngleAxisd(theta, phi_rad / theta).toRotationMatrix();
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& phi_rad) {
  const double theta = phi_rad.norm();
  return right_jacobian(phi_rad, std::cos(theta), std::sin(theta));
}

Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& phi_rad, double cos_theta, double sin_theta) {
  const double theta = phi_rad.norm();
  const Eigen::Matrix3d k = skew(phi_rad);
  double a = 0.5;        // (1 - cos t) / t^2
  double b = 1.0 / 6.0;  // (t - sin t) / t^3
  if (theta >= kSmallAngleRad) {
    a = (1.0 - cos_theta) / (theta * theta);
    b = (theta - sin_theta) / (theta * theta * theta);
  }
  return Eigen::Matrix3d::Identity() - a * k + b * k * k;
}

}  // namespace occsim::engine
