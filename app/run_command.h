// occsim run: simulate a scene and write its run directory (channels.csv, summary.json,
// scene.resolved.toml, run.log).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace occsim::app {

struct RunOptions {
  std::string scene_path;
  std::string out_dir;            // empty: runs/<scene name>
  std::vector<std::string> sets;  // --set dotted.key=value overrides
};

// Runs the scene; returns kExitOk, or kExitUnstable when the simulation blew up (outputs up to
// that instant are still written). Throws scenes::InputError for bad input, before any output.
int run_scene(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
