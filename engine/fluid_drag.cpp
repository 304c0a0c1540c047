#include "engine/fluid_drag.h"

#include <cmath>

namespace occsim::engine {
namespace {

// Half-width across the flow of an ellipse with semi-axes a (x) and b (y), for a flow along
// (nx, ny): the ellipse's support function in the direction perpendicular to the flow.
double half_width_m(double a, double b, const Eigen::Vector3d& n) {
  return std::sqrt(a * a * n.y() * n.y() + b * b * n.x() * n.x());
}

struct AreaVisitor {
  const Eigen::Vector3d& n;
  double operator()(const body::Ellipsoid& e) const {
    return M_PI * half_width_m(e.semi_axis_x_m, e.semi_axis_y_m, n) * e.semi_axis_z_m;
  }
  double operator()(const body::EllipticalCylinder& c) const {
    return 2 * half_width_m(c.semi_axis_x_m, c.semi_axis_y_m, n) * c.length_m;
  }
  double operator()(const body::Sphere& s) const { return M_PI * s.radius_m * s.radius_m; }
  double operator()(const body::Frustum& f) const {
    return (f.proximal_radius_m + f.distal_radius_m) * f.length_m;
  }
};

}  // namespace

double projected_area_m2(const body::Solid& solid, const Eigen::Vector3d& flow_dir_S) {
  return std::visit(AreaVisitor{flow_dir_S}, solid);
}

Eigen::Vector3d drag_force_N(const body::Solid& solid, const Eigen::Matrix3d& R_WS,
                             const Eigen::Vector3d& v_centroid_mps,
                             const Eigen::Vector3d& v_fluid_mps, const FluidProperties& fluid) {
  const Eigen::Vector3d v_rel_S = R_WS.transpose() * (v_fluid_mps - v_centroid_mps);
  Eigen::Vector3d v_perp_S = v_rel_S;
  if (!std::holds_alternative<body::Sphere>(solid)) v_perp_S.z() = 0;
  const double speed = v_perp_S.norm();
  if (speed == 0) return Eigen::Vector3d::Zero();
  const double area = projected_area_m2(solid, v_perp_S / speed);
  const double c = 0.5 * fluid.density_kg_m3 * fluid.drag_coefficient * area;
  return R_WS * (c * speed * v_perp_S);
}

}  // namespace occsim::engine
