#include "engine/solid_support.h"

#include <cmath>

namespace occsim::engine {
namespace {

// Returns the point of a horizontal ellipse (semi-axes a, b) at height z farthest along d.
Eigen::Vector3d ellipse_support(double a, double b, double z, const Eigen::Vector3d& d) {
  const double norm = std::sqrt(a * a * d.x() * d.x() + b * b * d.y() * d.y());
  if (norm == 0) return {0, 0, z};
  return {a * a * d.x() / norm, b * b * d.y() / norm, z};
}

struct SupportVisitor {
  const Eigen::Vector3d& d;
  Eigen::Vector3d operator()(const body::Sphere& s) const { return s.radius_m * d.normalized(); }
  Eigen::Vector3d operator()(const body::Ellipsoid& e) const {
    const Eigen::Vector3d axes(e.semi_axis_x_m, e.semi_axis_y_m, e.semi_axis_z_m);
    const Eigen::Vector3d scaled = axes.cwiseProduct(d);
    return axes.cwiseProduct(scaled) / scaled.norm();
  }
  Eigen::Vector3d operator()(const body::EllipticalCylinder& c) const {
    const double z = d.z() >= 0 ? c.length_m / 2 : -c.length_m / 2;
    return ellipse_support(c.semi_axis_x_m, c.semi_axis_y_m, z, d);
  }
  Eigen::Vector3d operator()(const body::Frustum& f) const {
    const double proximal_z = -body::centroid_from_proximal_end_m(f);
    const Eigen::Vector3d top =
        ellipse_support(f.proximal_radius_m, f.proximal_radius_m, proximal_z, d);
    const Eigen::Vector3d bottom =
        ellipse_support(f.distal_radius_m, f.distal_radius_m, proximal_z + f.length_m, d);
    return top.dot(d) >= bottom.dot(d) ? top : bottom;
  }
};

constexpr int kRimPoints = 16;

void add_rim(std::vector<Eigen::Vector3d>& out, double a, double b, double z) {
  for (int i = 0; i < kRimPoints; ++i) {
    const double t = 2 * M_PI * i / kRimPoints;
    out.emplace_back(a * std::cos(t), b * std::sin(t), z);
  }
}

struct RimVisitor {
  std::vector<Eigen::Vector3d> operator()(const body::Sphere&) const { return {}; }
  std::vector<Eigen::Vector3d> operator()(const body::Ellipsoid&) const { return {}; }
  std::vector<Eigen::Vector3d> operator()(const body::EllipticalCylinder& c) const {
    std::vector<Eigen::Vector3d> out;
    add_rim(out, c.semi_axis_x_m, c.semi_axis_y_m, -c.length_m / 2);
    add_rim(out, c.semi_axis_x_m, c.semi_axis_y_m, c.length_m / 2);
    return out;
  }
  std::vector<Eigen::Vector3d> operator()(const body::Frustum& f) const {
    const double proximal_z = -body::centroid_from_proximal_end_m(f);
    std::vector<Eigen::Vector3d> out;
    add_rim(out, f.proximal_radius_m, f.proximal_radius_m, proximal_z);
    add_rim(out, f.distal_radius_m, f.distal_radius_m, proximal_z + f.length_m);
    return out;
  }
};

}  // namespace

std::vector<Eigen::Vector3d> rim_points_m(const body::Solid& solid) {
  return std::visit(RimVisitor{}, solid);
}

Eigen::Vector3d support_point_m(const body::Solid& solid, const Eigen::Vector3d& d) {
  return std::visit(SupportVisitor{d}, solid);
}

}  // namespace occsim::engine
