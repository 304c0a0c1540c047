// Huston's eq. 15.7 drag: D = C V^2 sin^2(alpha), perpendicular to the limb axis.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/fluid_drag.h"

namespace occsim::engine {
namespace {

const FluidProperties kWater{1000, 1.2};
const body::Frustum kShank{0.05, 0.03, 0.4};

TEST_CASE("drag on a limb is C V^2 sin^2(alpha) along the flow's part across the axis") {
  const double C = 0.5 * kWater.density_kg_m3 * kWater.drag_coefficient *
                   (kShank.proximal_radius_m + kShank.distal_radius_m) * kShank.length_m;
  // The limb tilted 30 degrees about y, moving at 2 m/s along x of W through still water.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()).matrix();
  const Eigen::Vector3d v(2, 0, 0);
  const Eigen::Vector3d F = drag_force_N(kShank, R, v, Eigen::Vector3d::Zero(), kWater);
  const Eigen::Vector3d axis = R.col(2);
  const double sin_alpha = v.normalized().cross(axis).norm();
  // Exact formulas in double precision: round-off only.
  CHECK(F.norm() == doctest::Approx(C * v.squaredNorm() * sin_alpha * sin_alpha).epsilon(1e-12));
  CHECK(std::abs(F.dot(axis)) < 1e-12);
  CHECK(F.dot(v) < 0);  // it resists the motion
}

TEST_CASE("flow along a limb's axis gives no drag, flow in the water moves the limb along") {
  const Eigen::Vector3d along(0, 0, 1.5);
  CHECK(drag_force_N(kShank, Eigen::Matrix3d::Identity(), along, Eigen::Vector3d::Zero(), kWater)
            .norm() == 0);
  const Eigen::Vector3d current(0.5, 0, 0);
  CHECK(drag_force_N(kShank, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), current, kWater)
            .x() > 0);
}

TEST_CASE("a sphere has no axis: the whole relative velocity counts, on its disc area") {
  const body::Sphere hand{0.045};
  const Eigen::Vector3d v(0, 0, 1);
  const Eigen::Vector3d F =
      drag_force_N(hand, Eigen::Matrix3d::Identity(), v, Eigen::Vector3d::Zero(), kWater);
  CHECK(F.z() == doctest::Approx(-0.5 * 1000 * 1.2 * M_PI * 0.045 * 0.045));
}

TEST_CASE(
    "an elliptical torso presents its breadth to flow from the front, its depth from the side") {
  const body::EllipticalCylinder torso{0.1, 0.16, 0.3};  // half depth, half breadth, length
  CHECK(projected_area_m2(torso, {1, 0, 0}) == doctest::Approx(2 * 0.16 * 0.3));
  CHECK(projected_area_m2(torso, {0, 1, 0}) == doctest::Approx(2 * 0.1 * 0.3));
}

}  // namespace
}  // namespace occsim::engine
