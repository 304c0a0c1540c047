// Rotation-vector calculus against finite differences and its own inverses.
#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include "engine/so3.h"

namespace occsim::engine {
namespace {

const Eigen::Vector3d kSamples[] = {
    {0.3, -0.2, 0.9}, {1e-6, 2e-6, -1e-6}, {0, 0, 3.1}, {-1.5, 1.0, 0.5}, {0, 0, 0}};

TEST_CASE("exp and log of a rotation vector are inverse up to pi") {
  for (const Eigen::Vector3d& phi : kSamples) {
    CAPTURE(phi.transpose());
    // Round-off of a few ulps per trigonometric call.
    CHECK((rotation_vector(rotation_from_vector(phi)) - phi).norm() < 1e-9);
    const Eigen::Matrix3d R = rotation_from_vector(phi);
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  }
}

TEST_CASE("the right Jacobian maps rotation-vector rates to body angular velocity") {
  const Eigen::Vector3d rate(0.7, -0.4, 0.2);
  const double h = 1e-6;
  for (const Eigen::Vector3d& phi : kSamples) {
    CAPTURE(phi.transpose());
    const Eigen::Matrix3d dR =
        (rotation_from_vector(phi + h * rate) - rotation_from_vector(phi - h * rate)) / (2 * h);
    const Eigen::Matrix3d omega_hat = rotation_from_vector(phi).transpose() * dR;
    const Eigen::Vector3d omega(omega_hat(2, 1), omega_hat(0, 2), omega_hat(1, 0));
    // Central differences with h = 1e-6: truncation h^2 ~ 1e-12, round-off 1e-16 / h ~ 1e-10.
    CHECK((right_jacobian(phi) * rate - omega).norm() < 1e-8);
  }
}

}  // namespace
}  // namespace occsim::engine
