// A force element: anything that adds loads to the body each step (gravity, joint resistance,
// joint drives, fluid drag; the vehicle issue adds pulses, contacts and belts).
#pragma once

#include <Eigen/Core>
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
  // Appends the points (W) that frames draw this element through at the body's state (a belt's
  // webbing: its rings and body points where they have ridden and sunk to); none by default.
  virtual void drawn_points_W(const BodyState& state, std::vector<Eigen::Vector3d>& out) const {
    (void)state;
    (void)out;
  }
  // Returns the name of the state this element carries from step to step ("" if none: its loads
  // depend on the body state and the time only). The settled state saves it (engine/settling.h).
  virtual std::string state_kind() const { return ""; }
  // Returns that state as numbers, exactly (integers and flags as whole numbers).
  virtual std::vector<double> state_words() const { return {}; }
  // Puts the element in a state state_words() returned for an element built alike; returns false
  // (changing nothing) if the words cannot be one (wrong count or values).
  virtual bool restore_state_words(const std::vector<double>& words) { return words.empty(); }
};

}  // namespace occsim::engine
