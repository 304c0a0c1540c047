#include "render/mesh.h"

#include <Eigen/Geometry>
#include <cmath>

namespace occsim::render {
namespace {

using Eigen::Vector3f;

// Appends a ring strip between two rings of `segments` vertices each (indices of their first
// vertices), the second ring further along +z. A ring that is a pole (all its vertices at one
// point) gets no triangle with two corners on it, which would have no area.
void strip(Mesh& m, std::uint32_t a, std::uint32_t b, int segments, bool a_pole = false,
           bool b_pole = false) {
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t i0 = static_cast<std::uint32_t>(i);
    const std::uint32_t i1 = static_cast<std::uint32_t>((i + 1) % segments);
    if (!b_pole) m.indices.insert(m.indices.end(), {a + i0, b + i1, b + i0});
    if (!a_pole) m.indices.insert(m.indices.end(), {a + i0, a + i1, b + i1});
  }
}

// Appends a flat cap at height z: a fan around its centre, facing +z or -z.
void cap(Mesh& m, float ax, float ay, float z, int segments, bool up) {
  const std::uint32_t centre = static_cast<std::uint32_t>(m.positions.size());
  const Vector3f n(0, 0, up ? 1.0f : -1.0f);
  m.positions.emplace_back(0, 0, z);
  m.normals.push_back(n);
  for (int i = 0; i < segments; ++i) {
    const float t =
        2 * static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(segments);
    m.positions.emplace_back(ax * std::cos(t), ay * std::sin(t), z);
    m.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t i0 = centre + 1 + static_cast<std::uint32_t>(i);
    const std::uint32_t i1 = centre + 1 + static_cast<std::uint32_t>((i + 1) % segments);
    if (up)
      m.indices.insert(m.indices.end(), {centre, i0, i1});
    else
      m.indices.insert(m.indices.end(), {centre, i1, i0});
  }
}

// Appends a ring of an elliptic cone side: radii (ax, ay) at z, normals of the side with the
// given slope (dr/dz).
void side_ring(Mesh& m, float ax, float ay, float z, float slope, int segments) {
  for (int i = 0; i < segments; ++i) {
    const float t =
        2 * static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(segments);
    const float c = std::cos(t), s = std::sin(t);
    m.positions.emplace_back(ax * c, ay * s, z);
    // Normal of the ellipse in the plane, tilted by the slope.
    m.normals.push_back(Vector3f(c / std::max(ax, 1e-6f), s / std::max(ay, 1e-6f), 0).normalized() +
                        Vector3f(0, 0, -slope));
    m.normals.back().normalize();
  }
}

Mesh tube(float ax0, float ay0, float z0, float ax1, float ay1, float z1, int segments) {
  Mesh m;
  const float slope = (0.5f * (ax1 + ay1) - 0.5f * (ax0 + ay0)) / (z1 - z0);
  side_ring(m, ax0, ay0, z0, slope, segments);
  side_ring(m, ax1, ay1, z1, slope, segments);
  strip(m, 0, static_cast<std::uint32_t>(segments), segments);
  cap(m, ax0, ay0, z0, segments, false);
  cap(m, ax1, ay1, z1, segments, true);
  return m;
}

Mesh ellipsoid(float a, float b, float c, int segments) {
  Mesh m;
  const int rings = segments / 2;
  for (int r = 0; r <= rings; ++r) {
    const float phi = static_cast<float>(M_PI) * static_cast<float>(r) / static_cast<float>(rings);
    for (int i = 0; i < segments; ++i) {
      const float t =
          2 * static_cast<float>(M_PI) * static_cast<float>(i) / static_cast<float>(segments);
      const Vector3f unit(std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), -std::cos(phi));
      m.positions.emplace_back(a * unit.x(), b * unit.y(), c * unit.z());
      m.normals.push_back(Vector3f(unit.x() / a, unit.y() / b, unit.z() / c).normalized());
    }
  }
  for (int r = 0; r < rings; ++r)
    strip(m, static_cast<std::uint32_t>(r * segments),
          static_cast<std::uint32_t>((r + 1) * segments), segments, r == 0, r + 1 == rings);
  return m;
}

struct MeshVisitor {
  int segments;
  Mesh operator()(const body::Ellipsoid& e) const {
    return ellipsoid(static_cast<float>(e.semi_axis_x_m), static_cast<float>(e.semi_axis_y_m),
                     static_cast<float>(e.semi_axis_z_m), segments);
  }
  Mesh operator()(const body::Sphere& s) const {
    const float r = static_cast<float>(s.radius_m);
    return ellipsoid(r, r, r, segments);
  }
  Mesh operator()(const body::EllipticalCylinder& c) const {
    const float a = static_cast<float>(c.semi_axis_x_m), b = static_cast<float>(c.semi_axis_y_m);
    const float h = static_cast<float>(c.length_m) / 2;
    return tube(a, b, -h, a, b, h, segments);
  }
  Mesh operator()(const body::Frustum& f) const {
    const float z0 = -static_cast<float>(body::centroid_from_proximal_end_m(f));
    const float z1 = z0 + static_cast<float>(f.length_m);
    const float r0 = static_cast<float>(f.proximal_radius_m),
                r1 = static_cast<float>(f.distal_radius_m);
    return tube(r0, r0, z0, r1, r1, z1, segments);
  }
};

}  // namespace

Mesh solid_mesh(const body::Solid& solid, int segments) {
  return std::visit(MeshVisitor{segments}, solid);
}

Mesh rectangle_mesh(const Vector3f& centre, const Vector3f& half_u, const Vector3f& half_v,
                    const Vector3f& n) {
  Mesh m;
  const std::pair<float, float> corners[] = {
      {-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}};
  for (const auto& [su, sv] : corners) {
    m.positions.push_back(centre + su * half_u + sv * half_v);
    m.normals.push_back(n);
  }
  // Wind the two triangles so that they face n.
  const bool facing = half_u.cross(half_v).dot(n) > 0;
  m.indices = facing ? std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}
                     : std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2};
  return m;
}

RibbonSpan ribbon_span(const Vector3f& p0, const Vector3f& p1, const Vector3f& side) {
  RibbonSpan s;
  s.start = p0;
  s.length_m = (p1 - p0).norm();
  const Vector3f along = s.length_m > 1e-9f ? Vector3f((p1 - p0) / s.length_m) : Vector3f::UnitX();
  Vector3f across = along.cross(side);
  if (across.norm() < 1e-6f) across = along.unitOrthogonal();
  across.normalize();
  s.R_WS.col(0) = along;
  s.R_WS.col(1) = across;
  s.R_WS.col(2) = along.cross(across);
  return s;
}

Mesh unit_ribbon_mesh(float width_m) {
  Mesh m;
  const float h = 0.5f * width_m;
  m.positions = {Vector3f(0, -h, 0), Vector3f(0, h, 0), Vector3f(1, h, 0), Vector3f(1, -h, 0)};
  m.normals.assign(4, Vector3f(0, 0, -1));
  // Counter-clockwise seen from -z.
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

Mesh ribbon_mesh(const std::vector<RibbonSpan>& spans, float width_m) {
  Mesh m;
  const Mesh unit = unit_ribbon_mesh(width_m);
  for (const RibbonSpan& span : spans) {
    const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
    for (std::size_t k = 0; k < unit.positions.size(); ++k) {
      const Vector3f& p = unit.positions[k];
      m.positions.push_back(span.start + span.R_WS * Vector3f(span.length_m * p.x(), p.y(), p.z()));
      m.normals.push_back(span.R_WS * unit.normals[k]);
    }
    for (std::uint32_t index : unit.indices) m.indices.push_back(base + index);
  }
  return m;
}

}  // namespace occsim::render
