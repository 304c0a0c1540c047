#include "engine/articulation.h"

namespace occsim::engine {
namespace {

Link link_for(const body::BodyModel& model, body::Segment s) {
  Link link;
  link.segment = s;
  link.mass_kg = model.segment(s).mass_kg;
  link.principal_inertia_kg_m2 = model.segment(s).principal_inertia_kg_m2;
  link.pivot_in_parent_m.setZero();
  link.pivot_in_child_m.setZero();
  return link;
}

Link joint_link(const body::BodyModel& model, body::Joint j, int parent) {
  Link link = link_for(model, model.joint(j).child);
  link.parent = parent;
  link.joint = j;
  link.pivot_in_parent_m = model.joint(j).pivot_in_parent_m;
  link.pivot_in_child_m = model.joint(j).pivot_in_child_m;
  return link;
}

}  // namespace

int Articulation::link_of(body::Segment s) const {
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k].segment == s) return static_cast<int>(k);
  return -1;
}

int Articulation::link_of(body::Joint j) const {
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k].joint == j) return static_cast<int>(k);
  return -1;
}

Eigen::Vector3d joint_centre_W_m(const Articulation& a, const BodyState& s, int k) {
  return s.links[k].p_WScm_m + s.links[k].R_WS * a.links[k].pivot_in_child_m;
}

Articulation full_body_articulation(const body::BodyModel& model) {
  Articulation a;
  a.links.push_back(link_for(model, body::Segment::lower_torso));
  for (const body::JointModel& j : model.joints)
    a.links.push_back(joint_link(model, j.joint, a.link_of(j.parent)));
  return a;
}

Articulation single_segment_articulation(const body::BodyModel& model, body::Segment s) {
  Articulation a;
  a.links.push_back(link_for(model, s));
  return a;
}

Articulation single_joint_articulation(const body::BodyModel& model, body::Joint joint) {
  Articulation a;
  a.fixed_base = true;
  a.links.push_back(link_for(model, model.joint(joint).parent));
  a.links.push_back(joint_link(model, joint, 0));
  return a;
}

}  // namespace occsim::engine
