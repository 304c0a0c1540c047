// The settled state: where settling (the MADYMO-style equilibrium pre-simulation before t = 0,
// engine/simulation.h) left the world and its force elements, exactly. A run started from it
// goes on bit for bit as the run that settled, so settling is done once per distinct settled
// state (a speed sweep settles once). Belts and pulses do not act before t = 0 and carry no
// state into it; the contacts carry their probes' contact states and hysteresis.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/force_element.h"
#include "engine/world.h"

namespace occsim::engine {

// The carried state of one force element (ForceElement::state_kind and state_words).
struct ElementState {
  std::string kind;
  std::vector<double> words;
};

struct SettledState {
  long settle_steps = 0;              // steps settling took
  double kinetic_energy_J = 0;        // whole-body kinetic energy when it ended
  WorldSnapshot world;                // at t = 0
  std::vector<ElementState> elements;  // the elements that carry state, in their order
};

// Returns the present state of the world and the elements as a settled state.
SettledState capture_settled_state(const World& world,
                                   const std::vector<std::unique_ptr<ForceElement>>& elements,
                                   long settle_steps, double kinetic_energy_J);

// Puts the world (at t = 0) and the elements in the settled state; returns "" or, changing
// nothing, why the state does not fit them (another body or other elements).
std::string restore_settled_state(const SettledState& s, World& world,
                                  std::vector<std::unique_ptr<ForceElement>>& elements);

}  // namespace occsim::engine
