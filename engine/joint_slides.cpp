#include "engine/joint_slides.h"

namespace occsim::engine {

JointSlides::JointSlides(const Articulation& a,
                         const std::array<JointResistance, body::kJointCount>& r) {
  for (std::size_t k = 1; k < a.links.size(); ++k) {
    const body::Joint j = *a.links[k].joint;
    const JointResistance& law = r[body::index_of(j)];
    for (int i = 0; i < 3; ++i)
      if (a.links[k].slides[i])
        slides_.push_back({static_cast<int>(k), i, j, law.slide_stiffness_N_per_m[i],
                           law.slide_damping_Ns_per_m[i]});
  }
}

void JointSlides::add_loads(const BodyState& state, Loads& loads) {
  for (Slide& s : slides_) {
    const JointState& js = state.joints[s.link];
    s.slide_m = js.slide_P_m[s.axis];
    s.force_N = -s.stiffness_N_per_m * s.slide_m - s.damping_Ns_per_m * js.slide_rate_P_mps[s.axis];
    loads.joint_slide_force_P_N[s.link][s.axis] += s.force_N;
  }
}

std::vector<std::string> JointSlides::channel_names() const {
  std::vector<std::string> names;
  for (const Slide& s : slides_) {
    const std::string prefix = std::string(body::name_of(s.joint)) + "_slide_" + "xyz"[s.axis];
    names.push_back(prefix + "_mm");
    names.push_back(prefix + "_N");
  }
  return names;
}

void JointSlides::channel_values(std::vector<double>& out) const {
  for (const Slide& s : slides_) {
    out.push_back(1e3 * s.slide_m);
    out.push_back(s.force_N);
  }
}

Articulation with_sliding_joints(Articulation a,
                                 const std::array<JointResistance, body::kJointCount>& r) {
  for (std::size_t k = 1; k < a.links.size(); ++k)
    for (int i = 0; i < 3; ++i)
      a.links[k].slides[i] = r[body::index_of(*a.links[k].joint)].slide_stiffness_N_per_m[i] > 0;
  return a;
}

}  // namespace occsim::engine
