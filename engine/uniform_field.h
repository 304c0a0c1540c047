// The uniform field acting on every segment's mass in the scene frame: gravity and, when the
// scene frame is a decelerating vehicle, the pseudo-force -m a_vehicle(t) (exact for a
// translational pulse).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/articulation.h"
#include "engine/force_element.h"
#include "engine/pulse.h"

namespace occsim::engine {

class UniformField : public ForceElement {
 public:
  // Gravity g_W (m/s^2, W frame) and the vehicle pulse (nullptr: W is inertial).
  UniformField(const Articulation& a, const Eigen::Vector3d& g_W_mps2, const Pulse* pulse);
  // Adds m_k (g - a_vehicle(t)) to every link.
  void add_loads(const BodyState& state, Loads& loads) override;
  // Returns the acceleration of W (the vehicle) at time t, m/s^2 in W.
  Eigen::Vector3d frame_acceleration_W_mps2(double t_s) const;

 private:
  std::vector<double> mass_kg_;
  Eigen::Vector3d g_W_mps2_;
  const Pulse* pulse_;
};

}  // namespace occsim::engine
