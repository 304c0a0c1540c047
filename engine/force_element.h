// A force element: anything that adds loads to the body each step (gravity, joint resistance,
// joint drives, fluid drag; the vehicle issue adds pulses, contacts and belts).
#pragma once

#include <string>
#include <vector>

#include "engine/body_state.h"

namespace occsim::engine {

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  // Adds this element's loads for the state (at state.time_s) to `loads`.
  virtual void add_loads(const BodyState& state, Loads& loads) = 0;
  // Returns the names (with units) of the channels this element records; none by default.
  virtual std::vector<std::string> channel_names() const { return {}; }
  // Appends the values of those channels as of the last add_loads.
  virtual void channel_values(std::vector<double>& out) const { (void)out; }
};

}  // namespace occsim::engine
