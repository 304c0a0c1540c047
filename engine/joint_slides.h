// The law of the sliding joints (articulation.h: the neck's cervical column), a linear spring
// and dashpot on each axis i of the parent's frame that the joint centre slides along:
//   F_i = -k_i s_i - c_i ds_i/dt,
// s the slide (JointState::slide_P_m), k and c the joint's JointResistance::
// slide_stiffness_N_per_m and slide_damping_Ns_per_m, F on the child and, reversed, on the
// parent. It acts whether or not the joint's rotation is driven (a held or walking body's neck
// slides under the same law).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/articulation.h"
#include "engine/force_element.h"
#include "engine/joint_resistance.h"

namespace occsim::engine {

class JointSlides : public ForceElement {
 public:
  // The law of every link of `a` that slides, from its joint's resistance in `r` (indexed by
  // body::Joint).
  JointSlides(const Articulation& a, const std::array<JointResistance, body::kJointCount>& r);
  // Adds each sliding joint's force along its slide axes.
  void add_loads(const BodyState& state, Loads& loads) override;
  // Channels, per sliding joint and axis (x, y, z of the parent): <joint>_slide_<axis>_mm (s) and
  // <joint>_slide_<axis>_N (F on the child), as of the last add_loads.
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;

 private:
  struct Slide {
    int link;
    int axis;  // of the parent's frame: 0 x, 1 y, 2 z
    body::Joint joint;
    double stiffness_N_per_m;
    double damping_Ns_per_m;
    double slide_m = 0;
    double force_N = 0;
  };
  std::vector<Slide> slides_;
};

// Returns `a` with each joint made to slide along the parent's axes on which its resistance in
// `r` has a slide stiffness.
Articulation with_sliding_joints(Articulation a,
                                 const std::array<JointResistance, body::kJointCount>& r);

}  // namespace occsim::engine
