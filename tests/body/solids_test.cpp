// Each solid's closed-form mass properties against an independent numerical integration.
#include "body/solids.h"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "body/units.h"

using namespace occsim::body;
using units::kPi;

namespace {

// Mass properties of a solid of uniform unit density whose cross-section at height z (measured
// from its top end, 0..length) is an ellipse with semi-axes ax(z), ay(z): integrated slice by
// slice with the midpoint rule, using only the thin elliptical lamina's own inertia.
struct Integrated {
  double volume = 0;
  double centroid_z = 0;                              // from the top end
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  // about the centroid, unit density
};
Integrated integrate_slices(double length, const std::function<double(double)>& ax,
                            const std::function<double(double)>& ay) {
  const int n = 20000;
  const double dz = length / n;
  Integrated r;
  double first_moment = 0;
  for (int i = 0; i < n; ++i) {
    const double z = (i + 0.5) * dz;
    const double dv = kPi * ax(z) * ay(z) * dz;
    r.volume += dv;
    first_moment += z * dv;
  }
  r.centroid_z = first_moment / r.volume;
  for (int i = 0; i < n; ++i) {
    const double z = (i + 0.5) * dz;
    const double a = ax(z), b = ay(z);
    const double dv = kPi * a * b * dz;
    const double dz2 = (z - r.centroid_z) * (z - r.centroid_z);
    // Lamina: <x^2> = a^2/4, <y^2> = b^2/4.
    r.inertia += dv * Eigen::Vector3d(b * b / 4 + dz2, a * a / 4 + dz2, (a * a + b * b) / 4);
  }
  return r;
}

void check_against(const Solid& solid, const Integrated& expected) {
  const double volume = volume_m3(solid);
  // Midpoint rule with 20000 slices: relative error ~1e-9 for smooth profiles; 1e-6 leaves room
  // for the ellipsoid's square-root profile at its poles.
  CHECK(volume == doctest::Approx(expected.volume).epsilon(1e-6));
  CHECK(centroid_from_proximal_end_m(solid) == doctest::Approx(expected.centroid_z).epsilon(1e-6));
  const Eigen::Vector3d inertia = principal_inertia_kg_m2(solid, volume);  // unit density
  for (int k = 0; k < 3; ++k)
    CHECK(inertia(k) == doctest::Approx(expected.inertia(k)).epsilon(1e-6));
}

}  // namespace

TEST_CASE("Frustum mass properties match slice integration") {
  for (double rr : {0.02, 0.035, 0.05, 0.08}) {  // tapering, straight, and widening frusta
    const Frustum f{0.05, rr, 0.35};
    const auto r = [&](double z) {
      return f.proximal_radius_m + (rr - f.proximal_radius_m) * z / f.length_m;
    };
    CAPTURE(rr);
    check_against(f, integrate_slices(f.length_m, r, r));
  }
}

TEST_CASE("Ellipsoid mass properties match slice integration") {
  const Ellipsoid e{0.09, 0.07, 0.12};
  const auto s = [&](double z) {
    const double u = (z - e.semi_axis_z_m) / e.semi_axis_z_m;
    return std::sqrt(std::max(0.0, 1 - u * u));
  };
  check_against(e, integrate_slices(
                       2 * e.semi_axis_z_m, [&](double z) { return e.semi_axis_x_m * s(z); },
                       [&](double z) { return e.semi_axis_y_m * s(z); }));
}

TEST_CASE("Elliptical cylinder mass properties match slice integration") {
  const EllipticalCylinder c{0.11, 0.15, 0.4};
  check_against(c, integrate_slices(
                       c.length_m, [&](double) { return c.semi_axis_x_m; },
                       [&](double) { return c.semi_axis_y_m; }));
}

TEST_CASE("Sphere mass properties match slice integration") {
  const Sphere s{0.047};
  const auto r = [&](double z) {
    const double u = z - s.radius_m;
    return std::sqrt(std::max(0.0, s.radius_m * s.radius_m - u * u));
  };
  check_against(s, integrate_slices(2 * s.radius_m, r, r));
}

TEST_CASE("Frustum with equal radii is a circular cylinder") {
  const double r = 0.04, l = 0.3, m = 2.0;
  const Frustum f{r, r, l};
  CHECK(volume_m3(f) == doctest::Approx(kPi * r * r * l).epsilon(1e-14));
  CHECK(centroid_from_proximal_end_m(f) == doctest::Approx(l / 2).epsilon(1e-14));
  const Eigen::Vector3d i = principal_inertia_kg_m2(f, m);
  // Closed forms of the solid cylinder; 1e-13: the frustum's factors are rational in mu = 1.
  CHECK(i.x() == doctest::Approx(m * (3 * r * r + l * l) / 12).epsilon(1e-13));
  CHECK(i.z() == doctest::Approx(m * r * r / 2).epsilon(1e-13));
  const Eigen::Vector3d cylinder = principal_inertia_kg_m2(EllipticalCylinder{r, r, l}, m);
  CHECK((i - cylinder).norm() <= 1e-13 * i.norm());
}

TEST_CASE("Frustum tapering to a point is a cone") {
  const double r = 0.05, l = 0.3, m = 1.5;
  const Frustum cone{r, 0.0, l};
  CHECK(centroid_from_proximal_end_m(cone) == doctest::Approx(l / 4).epsilon(1e-14));
  const Eigen::Vector3d i = principal_inertia_kg_m2(cone, m);
  // Solid cone about its centroid: I_axis = 3/10 m R^2, I_transverse = 3/20 m R^2 + 3/80 m L^2.
  CHECK(i.z() == doctest::Approx(0.3 * m * r * r).epsilon(1e-13));
  CHECK(i.x() == doctest::Approx(0.15 * m * r * r + 3.0 / 80.0 * m * l * l).epsilon(1e-13));
}

TEST_CASE("Ellipsoid with equal axes is a sphere") {
  const double r = 0.06, m = 3.0;
  const Eigen::Vector3d e = principal_inertia_kg_m2(Ellipsoid{r, r, r}, m);
  const Eigen::Vector3d s = principal_inertia_kg_m2(Sphere{r}, m);
  CHECK((e - s).norm() <= 1e-15);
  CHECK(volume_m3(Ellipsoid{r, r, r}) == doctest::Approx(volume_m3(Sphere{r})).epsilon(1e-15));
}

TEST_CASE("Foot radius ratio puts the centroid at Hanavan's eta") {
  const double mu = frustum_radius_ratio_for_centroid(0.429);
  CHECK(mu > 0);
  CHECK(mu < 1);
  CHECK(frustum_centroid_fraction(mu) == doctest::Approx(0.429).epsilon(1e-14));
  // The ends of the admissible range: a cylinder (mu = 1) has eta = 1/2, a cone (mu = 0) 1/4.
  CHECK(frustum_radius_ratio_for_centroid(0.5) == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(frustum_radius_ratio_for_centroid(0.25) == doctest::Approx(0.0).epsilon(1e-14));
}
