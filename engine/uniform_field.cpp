#include "engine/uniform_field.h"

namespace occsim::engine {

UniformField::UniformField(const Articulation& a, const Eigen::Vector3d& g_W_mps2)
    : g_W_mps2_(g_W_mps2) {
  for (const Link& l : a.links) mass_kg_.push_back(l.mass_kg);
}

void UniformField::add_loads(const BodyState&, Loads& loads) {
  for (std::size_t k = 0; k < mass_kg_.size(); ++k) loads.force_W_N[k] += mass_kg_[k] * g_W_mps2_;
}

}  // namespace occsim::engine
