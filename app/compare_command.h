// occsim compare RUN_DIR REFERENCE: rates a run's channels against a test's records with the
// ISO/TS 18571 objective rating (post/objective_rating.h). The reference is a CSV (time_s,
// then channels, units in the names; # comments) or an ISO-MME data set (its folder or .mme,
// channels named by their code or their "Name of the channel"). Each pair is rated over the
// interval both cover, on the run's instants, the reference interpolated linearly onto them.
// Writes OUT/compare.csv (one row per pair: interval, shift, the four scores, rating, grade, the
// corridors' half widths), OUT/compare_curves.csv (channel, time_s, reference, simulation) and
// OUT/plots/compare_<channel>.png (reference, simulation and the corridors), OUT defaulting to
// RUN_DIR/compare; prints the table.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace occsim::app {

struct CompareOptions {
  std::string run_dir;
  std::string reference;
  std::vector<std::string> channels;  // NAME=REF_NAME; none: every name both have
  std::string out_dir;                // default RUN_DIR/compare
  bool plot = true;
};

// Runs occsim compare; returns the exit code. Throws scenes::InputError for bad input.
int compare_run(const CompareOptions& o, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
