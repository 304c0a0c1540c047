// A force element: anything that adds loads to the body each step (gravity, joint resistance,
// joint drives, fluid drag; the vehicle issue adds pulses, contacts and belts).
#pragma once

#include "engine/body_state.h"

namespace occsim::engine {

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  // Adds this element's loads for the state (at state.time_s) to `loads`.
  virtual void add_loads(const BodyState& state, Loads& loads) = 0;
};

}  // namespace occsim::engine
