// occsim sweep: many runs of one scene over swept values, in parallel child processes, resumable,
// shardable, and assembled into sweep.csv (one row per case, in plan order, whatever ran where).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace occsim::app {

struct SweepOptions {
  std::string scene_path;
  std::vector<std::string> params;  // --param key=start:stop:step or key=a,b,c
  int jobs = 0;                     // 0: one per core
  std::string out_dir;
  std::string render = "none";  // none, first, all
  std::string shard;            // "I/N": run the I-th of N shares (1-based)
  std::string merge_dir;        // --merge DIR: assemble sweep.csv only
  bool plot = true;             // plots/ of every criterion when matplotlib is installed
};

// Runs (or merges) a sweep; returns the exit code. Throws scenes::InputError for bad input.
int run_sweep(const SweepOptions& options, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
