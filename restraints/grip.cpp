#include "restraints/grip.h"

#include <utility>

namespace occsim::restraints {

Grips::Grips(std::vector<GripSpec> grips)
    : grips_(std::move(grips)), released_(grips_.size(), false), force_N_(grips_.size(), 0) {}

void Grips::add_loads(const engine::BodyState& state, engine::Loads& loads) {
  for (std::size_t g = 0; g < grips_.size(); ++g) {
    force_N_[g] = 0;
    if (released_[g]) continue;
    const GripSpec& s = grips_[g];
    const engine::LinkState& hand = state.links[s.link];
    const Eigen::Vector3d f =
        -s.stiffness_N_per_m * (hand.p_WScm_m - s.rim_W_m) - s.damping_Ns_per_m * hand.v_WScm_mps;
    if (state.time_s >= 0 && f.norm() > s.release_force_N) {  // settling never lets go
      released_[g] = true;
      continue;
    }
    force_N_[g] = f.norm();
    loads.force_W_N[s.link] += f;
  }
}

std::vector<std::string> Grips::channel_names() const {
  std::vector<std::string> names;
  for (const GripSpec& g : grips_) names.push_back("grip_" + g.name + "_N");
  return names;
}

void Grips::channel_values(std::vector<double>& out) const {
  out.insert(out.end(), force_N_.begin(), force_N_.end());
}

std::vector<double> Grips::state_words() const {
  std::vector<double> w;
  for (bool r : released_) w.push_back(r ? 1 : 0);
  return w;
}

bool Grips::restore_state_words(const std::vector<double>& words) {
  if (words.size() != released_.size()) return false;
  for (double w : words)
    if (w != 0 && w != 1) return false;
  for (std::size_t g = 0; g < words.size(); ++g) released_[g] = words[g] == 1;
  return true;
}

}  // namespace occsim::restraints
