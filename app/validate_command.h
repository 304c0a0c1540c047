// occsim validate: runs every shipped validation case (app/validation.h), or those --case names,
// and reports how the occupant stands against the human data: each recorded channel's ISO/TS
// 18571 rating and grade, each published band with the run's value (inside: within one SD of the
// mean; near: within two), each published trend (holds or fails), and the default joint
// resistance's passive moments against Anderson's curves (app/passive_moment_check.h). Prints
// the table and writes OUT/validate.csv (case, kind, item, value, reference, score, verdict),
// OUT/report.md (the table, the kinematic sequences and the plots), OUT/<case>/ (sequence.png:
// the run at 0-200 ms, app/kinematic_sequence.h; compare.csv, compare_curves.csv, plots/: each
// rated channel over its record), OUT/bands/ (bands.csv, plots/bands.png: every published band
// with the run's value) and OUT/joint_moments/ (the curves, plots/: a moment-angle plot per joint
// axis), all into a temporary folder that replaces OUT only once complete
// (app/run_directory.h). The verdicts are results, not failures: it exits 0 when every case ran
// (kExitNoPlots when plots failed).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace occsim::app {

struct ValidateOptions {
  std::string root = ".";  // occsim's source tree (scenes/validation, assets)
  std::string out_dir = "runs/validate";
  // Overrides for every case, after its own (e.g. occupant.model=huston17: the same validation
  // of another body or parameter set).
  std::vector<std::string> sets;
  // The cases to run, each a case's name or the start of names (forman: both Forman cases); all
  // when empty. A published trend is judged when both its cases run.
  std::vector<std::string> cases;
  // Draw the kinematic sequences (OSMesa) and the overlay, band and moment-angle plots (needs
  // matplotlib).
  bool plot = true;
};

// Runs occsim validate; returns the exit code. Throws scenes::InputError for bad input.
int validate_run(const ValidateOptions& o, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
