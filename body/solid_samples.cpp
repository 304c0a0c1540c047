#include "body/solid_samples.h"

#include <algorithm>
#include <cmath>

namespace occsim::body {
namespace {

int divisions(double length_m, double spacing_m) {
  return std::max(2, static_cast<int>(std::ceil(length_m / spacing_m)));
}

// Patches of the ellipsoid (semi-axes a, b, c) by the polar angle theta and the azimuth phi.
void ellipsoid_surface(const Eigen::Vector3d& axes, double spacing_m,
                       std::vector<SurfacePatch>& out) {
  const int n_theta = divisions(M_PI * axes.maxCoeff(), spacing_m);
  const double d_theta = M_PI / n_theta;
  for (int i = 0; i < n_theta; ++i) {
    const double theta = (i + 0.5) * d_theta;
    const double ring = 2 * M_PI * std::sin(theta) * std::max(axes.x(), axes.y());
    const int n_phi = divisions(ring, spacing_m);
    const double d_phi = 2 * M_PI / n_phi;
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const Eigen::Vector3d u(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      const Eigen::Vector3d p = axes.cwiseProduct(u);
      const Eigen::Vector3d dp_dtheta = axes.cwiseProduct(Eigen::Vector3d(
          std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), -std::sin(theta)));
      const Eigen::Vector3d dp_dphi = axes.cwiseProduct(
          Eigen::Vector3d(-std::sin(theta) * std::sin(phi), std::sin(theta) * std::cos(phi), 0));
      const Eigen::Vector3d n = dp_dtheta.cross(dp_dphi);
      out.push_back({p, n.normalized(), n.norm() * d_theta * d_phi});
    }
  }
}

// Patches of an elliptical disc (semi-axes a, b) at height z facing +z (up = true) or -z.
void disc_surface(double a, double b, double z, bool up, double spacing_m,
                  std::vector<SurfacePatch>& out) {
  const int n_r = divisions(std::max(a, b), spacing_m);
  for (int i = 0; i < n_r; ++i) {
    const double r0 = static_cast<double>(i) / n_r, r1 = static_cast<double>(i + 1) / n_r;
    const double r = 0.5 * (r0 + r1);
    const int n_phi = divisions(2 * M_PI * r * std::max(a, b), spacing_m);
    const double d_phi = 2 * M_PI / n_phi;
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * d_phi;
      out.push_back({{a * r * std::cos(phi), b * r * std::sin(phi), z},
                     {0, 0, up ? 1.0 : -1.0},
                     a * b * 0.5 * (r1 * r1 - r0 * r0) * d_phi});
    }
  }
}

// Patches of the side of a tapered elliptical cylinder from z0 (semi-axes a0, b0) to z1 (a1, b1).
void side_surface(double z0, double a0, double b0, double z1, double a1, double b1,
                  double spacing_m, std::vector<SurfacePatch>& out) {
  const int n_z = divisions(z1 - z0, spacing_m);
  const int n_phi = divisions(2 * M_PI * std::max({a0, b0, a1, b1}), spacing_m);
  const double dz = (z1 - z0) / n_z, d_phi = 2 * M_PI / n_phi;
  const double da = (a1 - a0) / (z1 - z0), db = (b1 - b0) / (z1 - z0);
  for (int i = 0; i < n_z; ++i) {
    const double z = z0 + (i + 0.5) * dz;
    const double a = a0 + da * (z - z0), b = b0 + db * (z - z0);
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * d_phi;
      const double c = std::cos(phi), s = std::sin(phi);
      const Eigen::Vector3d dp_dphi(-a * s, b * c, 0);
      const Eigen::Vector3d dp_dz(da * c, db * s, 1);
      const Eigen::Vector3d n = dp_dphi.cross(dp_dz);
      out.push_back({{a * c, b * s, z}, n.normalized(), n.norm() * d_phi * dz});
    }
  }
}

struct SurfaceVisitor {
  double spacing_m;
  std::vector<SurfacePatch>& out;
  void operator()(const Sphere& s) const {
    ellipsoid_surface(Eigen::Vector3d::Constant(s.radius_m), spacing_m, out);
  }
  void operator()(const Ellipsoid& e) const {
    ellipsoid_surface({e.semi_axis_x_m, e.semi_axis_y_m, e.semi_axis_z_m}, spacing_m, out);
  }
  void operator()(const EllipticalCylinder& c) const {
    const double h = c.length_m / 2;
    side_surface(-h, c.semi_axis_x_m, c.semi_axis_y_m, h, c.semi_axis_x_m, c.semi_axis_y_m,
                 spacing_m, out);
    disc_surface(c.semi_axis_x_m, c.semi_axis_y_m, -h, false, spacing_m, out);
    disc_surface(c.semi_axis_x_m, c.semi_axis_y_m, h, true, spacing_m, out);
  }
  void operator()(const Frustum& f) const {
    const double top = -centroid_from_proximal_end_m(f), bottom = top + f.length_m;
    const double R = f.proximal_radius_m, RR = f.distal_radius_m;
    side_surface(top, R, R, bottom, RR, RR, spacing_m, out);
    disc_surface(R, R, top, false, spacing_m, out);
    disc_surface(RR, RR, bottom, true, spacing_m, out);
  }
};

struct InsideVisitor {
  const Eigen::Vector3d& p;
  bool operator()(const Sphere& s) const { return p.norm() <= s.radius_m; }
  bool operator()(const Ellipsoid& e) const {
    return p.cwiseQuotient(Eigen::Vector3d(e.semi_axis_x_m, e.semi_axis_y_m, e.semi_axis_z_m))
               .squaredNorm() <= 1;
  }
  bool operator()(const EllipticalCylinder& c) const {
    const double x = p.x() / c.semi_axis_x_m, y = p.y() / c.semi_axis_y_m;
    return std::abs(p.z()) <= c.length_m / 2 && x * x + y * y <= 1;
  }
  bool operator()(const Frustum& f) const {
    const double top = -centroid_from_proximal_end_m(f);
    const double t = (p.z() - top) / f.length_m;
    if (t < 0 || t > 1) return false;
    const double r = f.proximal_radius_m + t * (f.distal_radius_m - f.proximal_radius_m);
    return p.head<2>().norm() <= r;
  }
};

// Returns the half extents of the solid's bounding box (solid frame, about the centroid) and
// the box's centre.
std::pair<Eigen::Vector3d, Eigen::Vector3d> bounding_box(const Solid& solid) {
  struct Box {
    std::pair<Eigen::Vector3d, Eigen::Vector3d> operator()(const Sphere& s) const {
      return {Eigen::Vector3d::Constant(s.radius_m), Eigen::Vector3d::Zero()};
    }
    std::pair<Eigen::Vector3d, Eigen::Vector3d> operator()(const Ellipsoid& e) const {
      return {{e.semi_axis_x_m, e.semi_axis_y_m, e.semi_axis_z_m}, Eigen::Vector3d::Zero()};
    }
    std::pair<Eigen::Vector3d, Eigen::Vector3d> operator()(const EllipticalCylinder& c) const {
      return {{c.semi_axis_x_m, c.semi_axis_y_m, c.length_m / 2}, Eigen::Vector3d::Zero()};
    }
    std::pair<Eigen::Vector3d, Eigen::Vector3d> operator()(const Frustum& f) const {
      const double r = std::max(f.proximal_radius_m, f.distal_radius_m);
      const double top = -centroid_from_proximal_end_m(f);
      return {{r, r, f.length_m / 2}, {0, 0, top + f.length_m / 2}};
    }
  };
  return std::visit(Box{}, solid);
}

}  // namespace

bool solid_contains(const Solid& solid, const Eigen::Vector3d& p_m) {
  return std::visit(InsideVisitor{p_m}, solid);
}

// Returns the groups of kSampleGroup consecutive samples, each with the sphere about its points'
// mean that holds them.
template <class Sample>
std::vector<SampleGroup> sample_groups(const std::vector<Sample>& samples) {
  std::vector<SampleGroup> groups;
  for (std::size_t first = 0; first < samples.size(); first += kSampleGroup) {
    SampleGroup g{first, std::min(kSampleGroup, samples.size() - first)};
    for (std::size_t i = first; i < first + g.count; ++i) g.centre_m += samples[i].p_m;
    g.centre_m /= static_cast<double>(g.count);
    for (std::size_t i = first; i < first + g.count; ++i)
      g.radius_m = std::max(g.radius_m, (samples[i].p_m - g.centre_m).norm());
    groups.push_back(g);
  }
  return groups;
}

SolidSamples solid_samples(const Solid& solid, double patch_spacing_m, double cell_spacing_m) {
  SolidSamples out;
  std::visit(SurfaceVisitor{patch_spacing_m, out.surface}, solid);
  const auto [half, centre] = bounding_box(solid);
  Eigen::Vector3i n;
  for (int k = 0; k < 3; ++k) n[k] = divisions(2 * half[k], cell_spacing_m);
  const Eigen::Vector3d cell = (2 * half).cwiseQuotient(n.cast<double>());
  for (int i = 0; i < n.x(); ++i)
    for (int j = 0; j < n.y(); ++j)
      for (int k = 0; k < n.z(); ++k) {
        const Eigen::Vector3d p =
            centre - half + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        if (solid_contains(solid, p)) out.volume.push_back({p, cell.prod()});
      }
  double sum = 0;
  for (const VolumeCell& c : out.volume) sum += c.volume_m3;
  for (VolumeCell& c : out.volume) c.volume_m3 *= volume_m3(solid) / sum;
  out.surface_groups = sample_groups(out.surface);
  out.volume_groups = sample_groups(out.volume);
  return out;
}

}  // namespace occsim::body
