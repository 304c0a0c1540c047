#include "engine/seated_pose.h"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/solid_support.h"

namespace occsim::engine {
namespace {

// How far beyond a face's edges a segment still counts as over it, for the report.
constexpr double kNearMissM = 0.02;

// Returns the lowest point in W (largest z: z points down) of a foot's rear (first) or front
// (last) cross-section.
Eigen::Vector3d lowest_rim_point_W(const body::Solid& foot, const LinkState& ls, bool front) {
  const std::vector<ContactProbe> probes = contact_probes(foot);
  const ContactProbe& rim = front ? probes.back() : probes.front();
  const Eigen::Vector3d down_S = ls.R_WS.transpose() * Eigen::Vector3d::UnitZ();
  return ls.p_WScm_m + ls.R_WS * probe_support_m(foot, rim, down_S);
}

}  // namespace

SeatedPose seated_pose(const body::BodyModel& model, const Articulation& a, const BodyState& s,
                       const std::vector<ContactSurface>& surfaces) {
  using body::Joint;
  using body::Segment;
  SeatedPose pose;
  pose.h_point_W_m = 0.5 * (joint_centre_W_m(a, s, a.link_of(Joint::r_hip)) +
                            joint_centre_W_m(a, s, a.link_of(Joint::l_hip)));
  const Joint knees[] = {Joint::r_knee, Joint::l_knee};
  const Segment feet[] = {Segment::r_foot, Segment::l_foot};
  for (int i = 0; i < 2; ++i) {
    pose.knee_W_m[i] = joint_centre_W_m(a, s, a.link_of(knees[i]));
    const LinkState& foot = s.links[a.link_of(feet[i])];
    pose.heel_W_m[i] = lowest_rim_point_W(model.segment(feet[i]).solid, foot, false);
    pose.toe_W_m[i] = lowest_rim_point_W(model.segment(feet[i]).solid, foot, true);
  }
  for (const ContactSurface& surface : surfaces) {
    // The body's own surfaces overlap their neighbours at the joints; seating is about the
    // vehicle's.
    if (surface.carrier >= 0) continue;
    const ContactFace f = face_in_world(surface, surface.faces.front(), s);
    const Eigen::Vector3d v = f.normal_W.cross(f.u_W);
    SurfaceClearance nearest{surface.name, Segment::head, INFINITY};
    for (std::size_t k = 0; k < a.links.size(); ++k) {
      const LinkState& ls = s.links[k];
      // A segment whose centre is behind the face is on its other side, not pressed into it.
      if (f.normal_W.dot(ls.p_WScm_m - f.point_W_m) < 0) continue;
      // Each cross-section's deepest point that lies over the face (long segments reach the
      // face with only a part of themselves: a shank's knee end, not its ankle).
      const body::Solid& solid = model.segment(a.links[k].segment).solid;
      const Eigen::Vector3d toward_S = -(ls.R_WS.transpose() * f.normal_W);
      for (const ContactProbe& probe : contact_probes(solid)) {
        const Eigen::Vector3d d =
            ls.p_WScm_m + ls.R_WS * probe_support_m(solid, probe, toward_S) - f.point_W_m;
        if (f.half_size_m.x() > 0 && (std::abs(d.dot(f.u_W)) > f.half_size_m.x() + kNearMissM ||
                                      std::abs(d.dot(v)) > f.half_size_m.y() + kNearMissM))
          continue;
        const double gap = f.normal_W.dot(d);
        if (gap < nearest.clearance_m) nearest = {surface.name, a.links[k].segment, gap};
      }
    }
    if (std::isfinite(nearest.clearance_m)) pose.clearances.push_back(nearest);
  }
  return pose;
}

}  // namespace occsim::engine
