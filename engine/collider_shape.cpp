#include "engine/collider_shape.h"

#include <btBulletCollisionCommon.h>

#include <cmath>

namespace occsim::engine {
namespace {

// Points per ring: 16 keeps a hull within 2 % of the true radius (1 - cos(pi/16)).
constexpr int kRingPoints = 16;
// Latitude rings of the ellipsoid hull, poles excluded.
constexpr int kEllipsoidRings = 7;

void add_ring(btConvexHullShape& hull, double a_x, double a_y, double z) {
  for (int i = 0; i < kRingPoints; ++i) {
    const double t = 2 * M_PI * i / kRingPoints;
    hull.addPoint(btVector3(a_x * std::cos(t), a_y * std::sin(t), z), false);
  }
}

struct ShapeVisitor {
  std::unique_ptr<btCollisionShape> operator()(const body::Sphere& s) const {
    return std::make_unique<btSphereShape>(s.radius_m);
  }
  std::unique_ptr<btCollisionShape> operator()(const body::Ellipsoid& e) const {
    auto hull = std::make_unique<btConvexHullShape>();
    hull->addPoint(btVector3(0, 0, e.semi_axis_z_m), false);
    hull->addPoint(btVector3(0, 0, -e.semi_axis_z_m), false);
    for (int r = 1; r <= kEllipsoidRings; ++r) {
      const double lat = M_PI * r / (kEllipsoidRings + 1) - M_PI / 2;
      add_ring(*hull, e.semi_axis_x_m * std::cos(lat), e.semi_axis_y_m * std::cos(lat),
               e.semi_axis_z_m * std::sin(lat));
    }
    return finish(std::move(hull));
  }
  std::unique_ptr<btCollisionShape> operator()(const body::EllipticalCylinder& c) const {
    auto hull = std::make_unique<btConvexHullShape>();
    add_ring(*hull, c.semi_axis_x_m, c.semi_axis_y_m, -c.length_m / 2);
    add_ring(*hull, c.semi_axis_x_m, c.semi_axis_y_m, c.length_m / 2);
    return finish(std::move(hull));
  }
  std::unique_ptr<btCollisionShape> operator()(const body::Frustum& f) const {
    // The frame's origin is the centroid, eta * SL below the proximal (R) end.
    const double proximal_z = -body::centroid_from_proximal_end_m(f);
    auto hull = std::make_unique<btConvexHullShape>();
    add_ring(*hull, f.proximal_radius_m, f.proximal_radius_m, proximal_z);
    add_ring(*hull, f.distal_radius_m, f.distal_radius_m, proximal_z + f.length_m);
    return finish(std::move(hull));
  }
  static std::unique_ptr<btCollisionShape> finish(std::unique_ptr<btConvexHullShape> hull) {
    hull->recalcLocalAabb();
    hull->setMargin(kColliderMarginM);
    return hull;
  }
};

}  // namespace

std::unique_ptr<btCollisionShape> collider_shape(const body::Solid& solid) {
  return std::visit(ShapeVisitor{}, solid);
}

}  // namespace occsim::engine
