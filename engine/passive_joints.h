// The passive resistance of every joint that is not driven by a prescribed motion.
#pragma once

#include <array>

#include "engine/articulation.h"
#include "engine/force_element.h"
#include "engine/joint_resistance.h"
#include "engine/maneuver.h"

namespace occsim::engine {

class PassiveJoints : public ForceElement {
 public:
  // Resistance per joint (indexed by body::Joint); joints that `motion` drives get none.
  PassiveJoints(const Articulation& a, const std::array<JointResistance, body::kJointCount>& r,
                const PrescribedMotion& motion);
  // Adds each passive joint's elastic, stop, damping and friction torque.
  void add_loads(const BodyState& state, Loads& loads) override;

 private:
  struct Passive {
    int link;
    body::Joint joint;
    JointResistance resistance;
  };
  std::vector<Passive> joints_;
};

}  // namespace occsim::engine
