// occsim settle: settles a scene's occupant (engine/simulation.h, before t = 0) and writes the
// settled state (scenes/settled_state_file.h), which occupant.initial_state starts runs from.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace occsim::app {

struct SettleOptions {
  std::string scene_path;
  std::string out_path;           // empty: <scene name>.settled.toml
  std::vector<std::string> sets;  // --set dotted.key=value overrides
};

// Settles the scene and writes its state; returns the exit code (app/exit_codes.h), printing
// "PATH: settled in N steps to E J" to out.
int settle_scene(const SettleOptions& o, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
