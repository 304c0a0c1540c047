// A uniform acceleration field acting on every segment's mass: gravity (and, in the vehicle
// frame, the pseudo-force of the vehicle's acceleration).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/articulation.h"
#include "engine/force_element.h"

namespace occsim::engine {

class UniformField : public ForceElement {
 public:
  // A field of constant acceleration g_W (m/s^2, W frame) on the articulation's segments.
  UniformField(const Articulation& a, const Eigen::Vector3d& g_W_mps2);
  // Adds m_k g to every link.
  void add_loads(const BodyState& state, Loads& loads) override;

 private:
  std::vector<double> mass_kg_;
  Eigen::Vector3d g_W_mps2_;
};

}  // namespace occsim::engine
