#include "engine/passive_joints.h"

namespace occsim::engine {

PassiveJoints::PassiveJoints(const Articulation& a,
                             const std::array<JointResistance, body::kJointCount>& r,
                             const PrescribedMotion& motion) {
  for (std::size_t k = 1; k < a.links.size(); ++k) {
    const body::Joint j = *a.links[k].joint;
    if (!motion.drives(j)) joints_.push_back({static_cast<int>(k), j, r[body::index_of(j)]});
  }
}

void PassiveJoints::add_loads(const BodyState& state, Loads& loads) {
  for (const Passive& p : joints_) {
    const JointState& js = state.joints[p.link];
    loads.joint_torque_C_Nm[p.link] += resistance_torque_child_Nm(
        p.joint, p.resistance, js.q_rad, js.q_rate_from_w, js.w_PC_in_child_rad_s);
  }
}

}  // namespace occsim::engine
