// The airbag's shape and its contact with the body's solids against closed forms: the unfolding
// ellipsoid, the solids' sampled areas, and a sphere pressed into a spherical bag (the lens
// volume of two spheres and the pressure times the cut circle's area).
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <utility>

#include "body/solid_samples.h"
#include "restraints/airbag.h"

namespace occsim::restraints {
namespace {

double area_m2(const body::SolidSamples& s) {
  double a = 0;
  for (const body::SurfacePatch& p : s.surface) a += p.area_m2;
  return a;
}

TEST_CASE("the sampled surfaces of the solids have their exact areas") {
  // The midpoint rule on 2 cm patches: within 0.5 % (the sphere's polar rows are the worst).
  CHECK(area_m2(body::solid_samples(body::Sphere{0.1}, 0.02, 0.02)) ==
        doctest::Approx(4 * M_PI * 0.01).epsilon(5e-3));
  const body::EllipticalCylinder c{0.1, 0.15, 0.3};
  const double h = 0.1, b = 0.15;  // Ramanujan's perimeter of the ellipse
  const double perimeter = M_PI * (3 * (h + b) - std::sqrt((3 * h + b) * (h + 3 * b)));
  CHECK(area_m2(body::solid_samples(c, 0.02, 0.02)) ==
        doctest::Approx(perimeter * 0.3 + 2 * M_PI * h * b).epsilon(5e-3));
  const body::Frustum f{0.06, 0.04, 0.35};
  const double slant = std::hypot(0.35, 0.02);
  CHECK(area_m2(body::solid_samples(f, 0.02, 0.02)) ==
        doctest::Approx(M_PI * (0.06 + 0.04) * slant + M_PI * (0.0036 + 0.0016)).epsilon(5e-3));
  // A closed surface's vector area is zero.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const body::SurfacePatch& p : body::solid_samples(f, 0.02, 0.02).surface)
    sum += p.area_m2 * p.normal;
  CHECK(sum.norm() < 1e-9);
}

TEST_CASE("the samples' groups cover them in order and each sphere holds its group's points") {
  // The bag passes over a group whose sphere lies wholly outside it: that is exact only if every
  // sample is in exactly one group and inside its sphere (to round-off, 1e-12 m).
  const body::SolidSamples s =
      body::solid_samples(body::EllipticalCylinder{0.1, 0.15, 0.3}, 0.02, 0.04);
  const auto check = [](const auto& samples, const std::vector<body::SampleGroup>& groups) {
    std::size_t next = 0;
    for (const body::SampleGroup& g : groups) {
      CHECK(g.first == next);
      CHECK(g.count > 0);
      CHECK(g.count <= body::kSampleGroup);
      for (std::size_t i = g.first; i < g.first + g.count; ++i)
        CHECK((samples[i].p_m - g.centre_m).norm() <= g.radius_m + 1e-12);
      next += g.count;
    }
    CHECK(next == samples.size());
  };
  check(s.surface, s.surface_groups);
  check(s.volume, s.volume_groups);
}

TEST_CASE("the bag unfolds from its module to its full ellipsoid") {
  AirbagShapeSpec spec;
  spec.module_W_m = {0.5, 0, -0.4};
  CHECK(airbag_ellipsoid(spec, spec.fire_s).semi_axes_m.x() == 0);
  const AirbagEllipsoid half = airbag_ellipsoid(spec, spec.fire_s + spec.unfold_s / 2);
  CHECK(unfolded_fraction(spec, spec.fire_s + spec.unfold_s / 2) == doctest::Approx(0.75));
  // The bag's back stays on the module.
  CHECK((half.centre_W_m - half.semi_axes_m.x() * spec.deploy_W - spec.module_W_m).norm() < 1e-12);
  const AirbagEllipsoid full = airbag_ellipsoid(spec, 1.0);
  CHECK(full.volume_m3() == doctest::Approx(full_volume_m3(spec)));
  CHECK(full.centre_W_m.x() == doctest::Approx(0.5 - spec.depth_semi_axis_m));
  CHECK(full.R_WB.determinant() == doctest::Approx(1));
}

TEST_CASE("a sphere pressed into a spherical bag: the lens volume and the cut circle's area") {
  // Two spheres, radii R (bag) and r (body), centres d apart: lens volume
  // V = pi (R + r - d)^2 (d^2 + 2 d r - 3 r^2 + 2 d R + 6 r R - 3 R^2) / (12 d); the body's
  // surface inside the bag has the vector area of the circle where the spheres cut, radius
  // a = sqrt(R^2 - x^2), x = (d^2 - r^2 + R^2) / (2 d), pointing toward the bag's centre.
  const double R = 0.3, r = 0.09;
  AirbagEllipsoid bag;
  bag.semi_axes_m = Eigen::Vector3d::Constant(R);
  const body::SolidSamples head = body::solid_samples(body::Sphere{r}, 0.01, 0.01);
  // Until d^2 < R^2 + r^2 the whole cap faces into the bag (the fabric covers all of it). The
  // 2 cm band that smooths the rim (half width h = 1 cm) adds volume of order (h / p)^2 for a
  // penetration p, as a lens's volume grows with p^2; with the 1 cm samples, measured: 13.5 % at
  // p = 20 mm, 3.0 % at 40 mm, 0.9 % at 60 mm, 0.2 % at 70 mm. Each is held to that, rounded up.
  const std::pair<double, double> cases[] = {
      {0.37, 0.15}, {0.35, 0.04}, {0.33, 0.01}, {0.32, 0.01}};
  for (const std::pair<double, double>& c : cases) {
    const double d = c.first, volume_tolerance = c.second;
    CAPTURE(d);
    const BagOverlap o = bag_overlap(bag, head, Eigen::Matrix3d::Identity(), {d, 0, 0});
    const double lens = M_PI * std::pow(R + r - d, 2) *
                        (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) /
                        (12 * d);
    const double x = (d * d - r * r + R * R) / (2 * d);
    const double circle = M_PI * (R * R - x * x);
    CHECK(o.volume_m3 == doctest::Approx(lens).epsilon(volume_tolerance).scale(0));
    // The area's error is second order in the band's width over the cut's radius (4-8 cm here):
    // within 1 % (0.3-0.9 % measured).
    CHECK(o.area_W_m2.x() == doctest::Approx(-circle).epsilon(0.01).scale(0));
    CHECK(std::abs(o.area_W_m2.y()) < 1e-6);
    // About the sphere's centre, pressure along the normals has no moment.
    CHECK(o.moment_W_m3.norm() < 1e-9);
  }
}

TEST_CASE("a sphere deep inside the bag is pushed out by the pressure over its front") {
  // The fabric covers the sphere where its outward normal n faces into the bag, against the
  // bag's outward normal at the point, there the radial direction from the bag's centre: with
  // the sphere's centre d from the bag's along x, where n . (d x + r n) < 0, the cap n_x < -r/d.
  // Its vector area is pi r^2 (1 - r^2 / d^2) toward the bag's centre, so the force -dP (vector
  // area) pushes the sphere away from the centre; swallowed whole, a body would feel nothing.
  const double R = 0.3, r = 0.09, d = 0.12;
  AirbagEllipsoid bag;
  bag.semi_axes_m = Eigen::Vector3d::Constant(R);
  const body::SolidSamples head = body::solid_samples(body::Sphere{r}, 0.01, 0.01);
  const BagOverlap o = bag_overlap(bag, head, Eigen::Matrix3d::Identity(), {d, 0, 0});
  // 1 %: the facing band (+/- 0.1 in cosine) is nearly symmetric about the cap's edge, and the
  // 1 cm patches (0.5 % measured).
  CHECK(o.area_W_m2.x() ==
        doctest::Approx(-M_PI * r * r * (1 - r * r / (d * d))).epsilon(0.01).scale(0));
  CHECK(o.volume_m3 == doctest::Approx(4.0 / 3.0 * M_PI * r * r * r).epsilon(0.01).scale(0));
}

}  // namespace
}  // namespace occsim::restraints
