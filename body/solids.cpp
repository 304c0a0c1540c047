#include "body/solids.h"

#include <cmath>

#include "body/units.h"

namespace occsim::body {
namespace {

using units::kPi;

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

// Hanavan's frustum shape factors (Eq. 11b-11f, Appendix C-28, C-29) for mu = RR/R.
struct FrustumFactors {
  double sigma;  // 1 + mu + mu^2
  double aa;     // AA = 9/(20 pi) (1 + mu + mu^2 + mu^3 + mu^4) / sigma^2
  double bb;     // BB = 3/80 (1 + 4 mu + 10 mu^2 + 4 mu^3 + mu^4) / sigma^2
};
FrustumFactors frustum_factors(double mu) {
  const double mu2 = mu * mu;
  const double mu3 = mu2 * mu;
  const double mu4 = mu2 * mu2;
  const double sigma = 1.0 + mu + mu2;
  return {sigma, 9.0 / (20.0 * kPi) * (1.0 + mu + mu2 + mu3 + mu4) / (sigma * sigma),
          3.0 / 80.0 * (1.0 + 4.0 * mu + 10.0 * mu2 + 4.0 * mu3 + mu4) / (sigma * sigma)};
}

}  // namespace

std::string_view kind_name(const Solid& solid) {
  return std::visit(
      Overloaded{[](const Ellipsoid&) { return "ellipsoid"; },
                 [](const EllipticalCylinder&) { return "elliptical_cylinder"; },
                 [](const Sphere&) { return "sphere"; }, [](const Frustum&) { return "frustum"; }},
      solid);
}

double volume_m3(const Solid& solid) {
  return std::visit(
      Overloaded{
          [](const Ellipsoid& e) {
            return 4.0 / 3.0 * kPi * e.semi_axis_x_m * e.semi_axis_y_m * e.semi_axis_z_m;
          },
          [](const EllipticalCylinder& c) {
            return kPi * c.semi_axis_x_m * c.semi_axis_y_m * c.length_m;
          },
          [](const Sphere& s) { return 4.0 / 3.0 * kPi * s.radius_m * s.radius_m * s.radius_m; },
          [](const Frustum& f) {
            const double r = f.proximal_radius_m;
            const double rr = f.distal_radius_m;
            return kPi / 3.0 * f.length_m * (r * r + r * rr + rr * rr);
          }},
      solid);
}

double axial_length_m(const Solid& solid) {
  return std::visit(Overloaded{[](const Ellipsoid& e) { return 2.0 * e.semi_axis_z_m; },
                               [](const EllipticalCylinder& c) { return c.length_m; },
                               [](const Sphere& s) { return 2.0 * s.radius_m; },
                               [](const Frustum& f) { return f.length_m; }},
                    solid);
}

double centroid_from_proximal_end_m(const Solid& solid) {
  if (const auto* f = std::get_if<Frustum>(&solid))
    return frustum_centroid_fraction(f->distal_radius_m / f->proximal_radius_m) * f->length_m;
  return 0.5 * axial_length_m(solid);
}

Eigen::Vector3d principal_inertia_kg_m2(const Solid& solid, double mass_kg) {
  const double m = mass_kg;
  return std::visit(
      Overloaded{
          // Eq. 2h-2j generalised to three semi-axes: I_x = m (b^2 + c^2) / 5, ...
          [m](const Ellipsoid& e) -> Eigen::Vector3d {
            const double a2 = e.semi_axis_x_m * e.semi_axis_x_m;
            const double b2 = e.semi_axis_y_m * e.semi_axis_y_m;
            const double c2 = e.semi_axis_z_m * e.semi_axis_z_m;
            return Eigen::Vector3d(m * (b2 + c2) / 5.0, m * (a2 + c2) / 5.0, m * (a2 + b2) / 5.0);
          },
          // Eq. 3j-3l with the errata: SIXX = SM (3 R^2 + SL^2) / 12 where R is the y semi-axis.
          [m](const EllipticalCylinder& c) -> Eigen::Vector3d {
            const double a2 = c.semi_axis_x_m * c.semi_axis_x_m;
            const double b2 = c.semi_axis_y_m * c.semi_axis_y_m;
            const double l2 = c.length_m * c.length_m;
            return Eigen::Vector3d(m * (3.0 * b2 + l2) / 12.0, m * (3.0 * a2 + l2) / 12.0,
                                   m * (a2 + b2) / 4.0);
          },
          // Eq. 5h-5j.
          [m](const Sphere& s) -> Eigen::Vector3d {
            return Eigen::Vector3d::Constant(0.4 * m * s.radius_m * s.radius_m);
          },
          // Eq. 11g-11i: SIXX = SM (AA SM / (DELTA SL) + BB SL^2), SIZZ = 2 AA SM^2 / (DELTA SL),
          // with the mass density DELTA = SM / volume.
          [m, &solid](const Frustum& f) -> Eigen::Vector3d {
            const FrustumFactors k = frustum_factors(f.distal_radius_m / f.proximal_radius_m);
            const double density = m / volume_m3(solid);
            const double transverse =
                m * (k.aa * m / (density * f.length_m) + k.bb * f.length_m * f.length_m);
            const double axial = 2.0 * k.aa * m * m / (density * f.length_m);
            return Eigen::Vector3d(transverse, transverse, axial);
          }},
      solid);
}

HanavanDimensions hanavan_dimensions(const Solid& solid) {
  return std::visit(Overloaded{[](const Ellipsoid& e) -> HanavanDimensions {
                                 return {e.semi_axis_z_m, e.semi_axis_x_m, 2.0 * e.semi_axis_z_m};
                               },
                               [](const EllipticalCylinder& c) -> HanavanDimensions {
                                 return {c.semi_axis_y_m, c.semi_axis_x_m, c.length_m};
                               },
                               [](const Sphere& s) -> HanavanDimensions {
                                 return {s.radius_m, s.radius_m, 2.0 * s.radius_m};
                               },
                               [](const Frustum& f) -> HanavanDimensions {
                                 return {f.proximal_radius_m, f.distal_radius_m, f.length_m};
                               }},
                    solid);
}

double frustum_centroid_fraction(double radius_ratio) {
  const double mu = radius_ratio;
  return (1.0 + 2.0 * mu + 3.0 * mu * mu) / (4.0 * (1.0 + mu + mu * mu));
}

double frustum_radius_ratio_for_centroid(double centroid_fraction) {
  // Eq. 11d rearranged: (4 eta - 3) mu^2 + (4 eta - 2) mu + (4 eta - 1) = 0. Program DESIGN takes
  // the root mu = (4 eta - 1) / (1 - 2 eta + sqrt(-12 eta^2 + 12 eta - 2)), the one in [0, 1]
  // for eta in [1/4, 1/2].
  const double eta = centroid_fraction;
  return (4.0 * eta - 1.0) / (1.0 - 2.0 * eta + std::sqrt(-12.0 * eta * eta + 12.0 * eta - 2.0));
}

}  // namespace occsim::body
