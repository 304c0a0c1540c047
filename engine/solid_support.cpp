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

ContactProbe section(double z, double a, double b) {
  ContactProbe p;
  p.z_m = z;
  p.semi_axis_x_m = a;
  p.semi_axis_y_m = b;
  for (int i = 0; i < kRimPoints; ++i) {
    const double t = 2 * M_PI * i / kRimPoints;
    p.rim_m.emplace_back(a * std::cos(t), b * std::sin(t), z);
  }
  return p;
}

// Sections from z_top to z_bottom with semi-axes interpolated linearly between the ends.
std::vector<ContactProbe> sections(double z_top, double z_bottom, double a_top, double b_top,
                                   double a_bottom, double b_bottom) {
  std::vector<ContactProbe> out;
  for (int i = 0; i < kContactSections; ++i) {
    const double f = static_cast<double>(i) / (kContactSections - 1);
    out.push_back(section(z_top + f * (z_bottom - z_top), a_top + f * (a_bottom - a_top),
                          b_top + f * (b_bottom - b_top)));
  }
  return out;
}

struct ProbeVisitor {
  std::vector<ContactProbe> operator()(const body::Sphere&) const {
    return {ContactProbe{true, 0, 0, 0, {}}};
  }
  std::vector<ContactProbe> operator()(const body::Ellipsoid&) const {
    return {ContactProbe{true, 0, 0, 0, {}}};
  }
  std::vector<ContactProbe> operator()(const body::EllipticalCylinder& c) const {
    return sections(-c.length_m / 2, c.length_m / 2, c.semi_axis_x_m, c.semi_axis_y_m,
                    c.semi_axis_x_m, c.semi_axis_y_m);
  }
  std::vector<ContactProbe> operator()(const body::Frustum& f) const {
    const double top = -body::centroid_from_proximal_end_m(f);
    return sections(top, top + f.length_m, f.proximal_radius_m, f.proximal_radius_m,
                    f.distal_radius_m, f.distal_radius_m);
  }
};

}  // namespace

Eigen::Vector3d support_point_m(const body::Solid& solid, const Eigen::Vector3d& d) {
  return std::visit(SupportVisitor{d}, solid);
}

std::vector<ContactProbe> contact_probes(const body::Solid& solid) {
  return std::visit(ProbeVisitor{}, solid);
}

Eigen::Vector3d probe_support_m(const body::Solid& solid, const ContactProbe& probe,
                                const Eigen::Vector3d& d) {
  if (probe.whole_solid) return support_point_m(solid, d);
  return ellipse_support(probe.semi_axis_x_m, probe.semi_axis_y_m, probe.z_m, d);
}

void probe_supports_m(const body::Solid& solid, const std::vector<ContactProbe>& probes,
                      const Eigen::Vector3d& d, Eigen::Vector3d* out) {
  const std::size_t n = probes.size();
  out[0] = probe_support_m(solid, probes[0], d);
  if (n == 1) return;
  out[n - 1] = probe_support_m(solid, probes[n - 1], d);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(n - 1);
    out[i] = out[0] + f * (out[n - 1] - out[0]);
  }
}

double bounding_radius_m(const body::Solid& solid) {
  // The farthest point of a convex solid from its centroid is a support point along one of its
  // axes or on an end rim.
  double r = 0;
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
  for (const Eigen::Vector3d& d : axes) r = std::max(r, support_point_m(solid, d).norm());
  for (const ContactProbe& p : contact_probes(solid))
    for (const Eigen::Vector3d& q : p.rim_m) r = std::max(r, q.norm());
  return r;
}

}  // namespace occsim::engine
