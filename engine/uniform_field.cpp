#include "engine/uniform_field.h"

namespace occsim::engine {

UniformField::UniformField(const Articulation& a, const Eigen::Vector3d& g_W_mps2,
                           const Pulse* pulse)
    : g_W_mps2_(g_W_mps2), pulse_(pulse) {
  for (const Link& l : a.links) mass_kg_.push_back(l.mass_kg);
}

Eigen::Vector3d UniformField::frame_acceleration_W_mps2(double t_s) const {
  if (pulse_ == nullptr) return Eigen::Vector3d::Zero();
  return {pulse_->accel_g(t_s) * kStandardGravity, 0, 0};
}

void UniformField::add_loads(const BodyState& state, Loads& loads) {
  const Eigen::Vector3d field = g_W_mps2_ - frame_acceleration_W_mps2(state.time_s);
  for (std::size_t k = 0; k < mass_kg_.size(); ++k) loads.force_W_N[k] += mass_kg_[k] * field;
}

}  // namespace occsim::engine
