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

void joint_loads(const Articulation& a, const BodyState& before, const Loads& loads,
                 const std::vector<Eigen::Vector3d>& accel_W,
                 const std::vector<Eigen::Vector3d>& alpha_W, std::vector<SectionLoad>& out) {
  const std::size_t n = a.links.size();
  // The loads are summed in W in `out`, then turned into the child frames.
  out.assign(n, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  const auto pivot_W = [&](std::size_t k) {
    return Eigen::Vector3d(before.links[k].p_WScm_m +
                           before.links[k].R_WS * a.links[k].pivot_in_child_m);
  };
  // Children come after their parents: from the last link back, each link's subtree is complete
  // when it is passed on to its parent.
  for (std::size_t k = n; k-- > 1;) {
    const LinkState& s = before.links[k];
    const Link& l = a.links[k];
    const Eigen::Matrix3d I_W =
        s.R_WS * l.principal_inertia_kg_m2.asDiagonal() * s.R_WS.transpose();
    const Eigen::Vector3d net = l.mass_kg * accel_W[k] - loads.force_W_N[k];
    const Eigen::Vector3d pivot_k = pivot_W(k);
    out[k].force_N += net;
    out[k].moment_Nm += I_W * alpha_W[k] + s.w_WS_rad_s.cross(I_W * s.w_WS_rad_s) +
                        (s.p_WScm_m - pivot_k).cross(net) - loads.torque_W_Nm[k];
    const int p = l.parent;
    if (p > 0) {
      out[p].force_N += out[k].force_N;
      out[p].moment_Nm += out[k].moment_Nm + (pivot_k - pivot_W(p)).cross(out[k].force_N);
    }
  }
  for (std::size_t k = 1; k < n; ++k) {
    const Eigen::Matrix3d R_SW = before.links[k].R_WS.transpose();
    out[k] = {R_SW * out[k].force_N, R_SW * out[k].moment_Nm};
  }
}

SectionLoad moved_to(const SectionLoad& load, const Articulation& a, int k,
                     const Eigen::Vector3d& point_in_child_m) {
  return {load.force_N,
          load.moment_Nm + (a.links[k].pivot_in_child_m - point_in_child_m).cross(load.force_N)};
}

MidShaftCut mid_shaft_cut(const body::BodyModel& model, const Articulation& a, body::Segment s) {
  const body::Frustum& f = std::get<body::Frustum>(model.segment(s).solid);
  // The part beyond the cut is itself a frustum, from the mean radius to the distal one.
  const body::Frustum distal{0.5 * (f.proximal_radius_m + f.distal_radius_m), f.distal_radius_m,
                             0.5 * f.length_m};
  MidShaftCut cut;
  cut.link = a.link_of(s);
  cut.distal_mass_kg = model.segment(s).mass_kg * body::volume_m3(distal) / body::volume_m3(f);
  // Solid frame: z from the proximal end toward the distal one, origin at the centroid.
  const double cut_z = 0.5 * f.length_m - body::centroid_from_proximal_end_m(f);
  cut.p_distal_com_m = {0, 0, cut_z + body::centroid_from_proximal_end_m(distal)};
  return cut;
}

Eigen::Vector3d mid_shaft_force_N(const Articulation& a, const MidShaftCut& cut,
                                  const BodyState& before, const Loads& loads,
                                  const std::vector<Eigen::Vector3d>& accel_W,
                                  const std::vector<Eigen::Vector3d>& alpha_W,
                                  const Eigen::Vector3d& g_field_W_mps2) {
  const int k = cut.link;
  const LinkState& s = before.links[k];
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < a.links.size(); ++i)
    if (static_cast<int>(i) != k && in_subtree(a, static_cast<int>(i), k))
      force += a.links[i].mass_kg * accel_W[i] - loads.force_W_N[i];
  // The part beyond the cut: its acceleration as a point of the segment; its field load, and the
  // segment's contact loads (all that is not the segment's field load).
  const Eigen::Vector3d r = s.R_WS * cut.p_distal_com_m;
  const Eigen::Vector3d accel =
      accel_W[k] + alpha_W[k].cross(r) + s.w_WS_rad_s.cross(s.w_WS_rad_s.cross(r));
  const Eigen::Vector3d contact = loads.force_W_N[k] - a.links[k].mass_kg * g_field_W_mps2;
  force += cut.distal_mass_kg * (accel - g_field_W_mps2) - contact;
  return s.R_WS.transpose() * force;
}

}  // namespace occsim::engine
