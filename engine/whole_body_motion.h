// Whole-body quantities of a body state: centre of mass, momenta, kinetic energy.
#pragma once

#include <Eigen/Core>

#include "engine/articulation.h"
#include "engine/body_state.h"

namespace occsim::engine {

struct WholeBodyMotion {
  double mass_kg = 0;
  Eigen::Vector3d p_WCm_m;                 // centre of mass in W
  Eigen::Vector3d v_WCm_mps;               // its velocity in W
  Eigen::Vector3d linear_momentum_W_Ns;    // sum of m v
  Eigen::Vector3d angular_momentum_W_Nms;  // about the centre of mass, W axes
  // Sum over segments of the magnitude of each segment's angular momentum about the centre of
  // mass: the scale against which a drift of the total is judged.
  double segment_angular_momentum_sum_Nms = 0;
  double kinetic_energy_J = 0;
};

// Returns the whole-body motion of a state.
WholeBodyMotion whole_body_motion(const Articulation& a, const BodyState& s);

}  // namespace occsim::engine
