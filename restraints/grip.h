// A hand's grip on the steering wheel: a spring-damper between the hand's centre and the point
// of the rim it holds (fixed in the vehicle), F = -k (p - p_rim) - c v, on the hand only, until
// the grip's force first exceeds release_force_N in the event (t >= 0; settling, the driver's
// getting comfortable, never lets go), after which the hand lets go for good (a driver's grip
// gives way in a crash; volunteers hold 200-500 N per hand). The rim point is where the posed
// hand's centre was before settling.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/force_element.h"

namespace occsim::restraints {

struct GripSpec {
  std::string name;  // channel grip_<name>_N
  int link = -1;     // the hand's link
  Eigen::Vector3d rim_W_m = Eigen::Vector3d::Zero();
  double stiffness_N_per_m = 5000;
  double damping_Ns_per_m = 100;
  double release_force_N = 400;
};

class Grips : public engine::ForceElement {
 public:
  explicit Grips(std::vector<GripSpec> grips);
  // Adds each holding grip's force on its hand; a grip whose force exceeds its release force lets
  // go (and adds nothing from then on).
  void add_loads(const engine::BodyState& state, engine::Loads& loads) override;
  // Channels: grip_<name>_N, the force of each grip (0 once released).
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // State: whether each grip has let go (a settled driver may keep holding).
  std::string state_kind() const override { return "grips"; }
  std::vector<double> state_words() const override;
  bool restore_state_words(const std::vector<double>& words) override;
  // Returns whether grip g has let go.
  bool released(std::size_t g) const { return released_[g]; }

 private:
  std::vector<GripSpec> grips_;
  std::vector<bool> released_;
  std::vector<double> force_N_;
};

}  // namespace occsim::restraints
