#include "engine/whole_body_motion.h"

#include <Eigen/Geometry>

namespace occsim::engine {

WholeBodyMotion whole_body_motion(const Articulation& a, const BodyState& s) {
  WholeBodyMotion w;
  w.p_WCm_m.setZero();
  w.linear_momentum_W_Ns.setZero();
  w.angular_momentum_W_Nms.setZero();
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    w.mass_kg += a.links[k].mass_kg;
    w.p_WCm_m += a.links[k].mass_kg * s.links[k].p_WScm_m;
    w.linear_momentum_W_Ns += a.links[k].mass_kg * s.links[k].v_WScm_mps;
  }
  w.p_WCm_m /= w.mass_kg;
  w.v_WCm_mps = w.linear_momentum_W_Ns / w.mass_kg;
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const Link& l = a.links[k];
    const LinkState& ls = s.links[k];
    const Eigen::Vector3d w_S = ls.R_WS.transpose() * ls.w_WS_rad_s;
    const Eigen::Vector3d spin_W = ls.R_WS * l.principal_inertia_kg_m2.cwiseProduct(w_S);
    const Eigen::Vector3d v_rel = ls.v_WScm_mps - w.v_WCm_mps;
    const Eigen::Vector3d L = spin_W + l.mass_kg * (ls.p_WScm_m - w.p_WCm_m).cross(v_rel);
    w.angular_momentum_W_Nms += L;
    w.segment_angular_momentum_sum_Nms += L.norm();
    w.kinetic_energy_J += 0.5 * l.mass_kg * ls.v_WScm_mps.squaredNorm() +
                          0.5 * w_S.dot(l.principal_inertia_kg_m2.cwiseProduct(w_S));
  }
  return w;
}

}  // namespace occsim::engine
