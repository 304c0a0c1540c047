#include "engine/section_load.h"

#include <Eigen/Geometry>

namespace occsim::engine {
namespace {

bool in_subtree(const Articulation& a, int i, int root) {
  for (; i >= 0; i = a.links[i].parent)
    if (i == root) return true;
  return false;
}

}  // namespace

SectionLoad section_load(const Articulation& a, int k, const BodyState& before, const Loads& loads,
                         const std::vector<Eigen::Vector3d>& accel_W,
                         const std::vector<Eigen::Vector3d>& alpha_W,
                         const std::optional<Eigen::Vector3d>& point_in_child_m) {
  const LinkState& child = before.links[k];
  const Eigen::Vector3d pivot_W =
      child.p_WScm_m + child.R_WS * point_in_child_m.value_or(a.links[k].pivot_in_child_m);
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    if (!in_subtree(a, static_cast<int>(i), k)) continue;
    const LinkState& s = before.links[i];
    const Link& l = a.links[i];
    const Eigen::Matrix3d I_W =
        s.R_WS * l.principal_inertia_kg_m2.asDiagonal() * s.R_WS.transpose();
    const Eigen::Vector3d r = s.p_WScm_m - pivot_W;
    const Eigen::Vector3d inertial = l.mass_kg * accel_W[i];
    force += inertial - loads.force_W_N[i];
    moment += I_W * alpha_W[i] + s.w_WS_rad_s.cross(I_W * s.w_WS_rad_s) + r.cross(inertial) -
              loads.torque_W_Nm[i] - r.cross(loads.force_W_N[i]);
  }
  return {child.R_WS.transpose() * force, child.R_WS.transpose() * moment};
}

}  // namespace occsim::engine
