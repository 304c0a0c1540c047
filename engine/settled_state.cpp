#include "engine/settled_state.h"

namespace occsim::engine {

SettledState capture_settled_state(const World& world,
                                   const std::vector<std::unique_ptr<ForceElement>>& elements,
                                   long settle_steps, double kinetic_energy_J) {
  SettledState s;
  s.settle_steps = settle_steps;
  s.kinetic_energy_J = kinetic_energy_J;
  s.world = world.snapshot();
  for (const auto& e : elements)
    if (const std::string kind = e->state_kind(); !kind.empty())
      s.elements.push_back({kind, e->state_words()});
  return s;
}

std::string restore_settled_state(const SettledState& s, World& world,
                                  std::vector<std::unique_ptr<ForceElement>>& elements) {
  const std::size_t links = world.articulation().links.size();
  if (s.world.q_joint_xyzw.size() != links || s.world.qdot_rad_s.size() != links ||
      s.world.angles_rad.size() != links || s.world.slide_P_m.size() != links ||
      s.world.slide_rate_P_mps.size() != links)
    return "it holds " + std::to_string(s.world.q_joint_xyzw.size()) +
           " links, the scene's body has " + std::to_string(links);
  for (std::size_t k = 1; k < links; ++k)
    for (int i = 0; i < 3; ++i)
      if (!world.articulation().links[k].slides[i] &&
          (s.world.slide_P_m[k][i] != 0 || s.world.slide_rate_P_mps[k][i] != 0))
        return "its joint " + std::to_string(k) + " slides along an axis the scene's does not";
  std::vector<ForceElement*> carrying;
  for (const auto& e : elements)
    if (!e->state_kind().empty()) carrying.push_back(e.get());
  if (carrying.size() != s.elements.size())
    return "it holds the state of " + std::to_string(s.elements.size()) +
           " force elements, the scene has " + std::to_string(carrying.size());
  for (std::size_t i = 0; i < carrying.size(); ++i)
    if (carrying[i]->state_kind() != s.elements[i].kind)
      return "its element " + std::to_string(i + 1) + " is \"" + s.elements[i].kind +
             "\", the scene's is \"" + carrying[i]->state_kind() + "\"";
  // Each element checks its words before the first one changes.
  std::vector<std::vector<double>> before;
  for (std::size_t i = 0; i < carrying.size(); ++i) {
    before.push_back(carrying[i]->state_words());
    if (!carrying[i]->restore_state_words(s.elements[i].words)) {
      for (std::size_t j = 0; j < i; ++j) carrying[j]->restore_state_words(before[j]);
      return "its " + s.elements[i].kind + " state does not fit the scene's (" +
             std::to_string(s.elements[i].words.size()) + " numbers, the scene's " +
             std::to_string(before[i].size()) + ")";
    }
  }
  world.restore(s.world, 0);
  return "";
}

}  // namespace occsim::engine
