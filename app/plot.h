// Plots of runs and sweeps through matplotlib and Debian's Python (/usr/bin/python3; the first
// python3 on PATH may lack matplotlib), driven by occsim: app/plot/occsim_plot.py, compiled in.
// Plots are made once per change: DIR/plots/.made_from holds a hash of the script and of the
// files they are drawn from, and the plots made; while both match, nothing is redrawn.
#pragma once

#include <ostream>
#include <string>

namespace occsim::app {

enum class PlotOutcome {
  made,           // DIR/plots/*.png drawn
  up_to_date,     // drawn before from the same files by the same script, all still there
  no_matplotlib,  // /usr/bin/python3 is missing or cannot import matplotlib: nothing drawn
  failed,         // the script failed; its last line went to `err`
};

// Writes DIR/plots/*.png for a run directory (kind "run": channels.csv or channels.npz, and
// summary.json), a sweep directory (kind "sweep": sweep.csv) or a comparison (kind "compare":
// compare.csv and compare_curves.csv of occsim compare), passive joint moments (kind
// "joint_moments": joint_moments.csv, joint_moment_onsets.csv of occsim validate), published
// regions (kind "regions": regions.csv, region_curves.csv of occsim validate) or published bands
// (kind "bands": bands.csv of occsim validate) unless they are up to date; returns what happened.
PlotOutcome make_plots(const std::string& kind, const std::string& dir, std::ostream& err);

// make_plots in two halves, so that something else runs while Python draws: the plots of DIR
// being drawn by a child process (or already settled: up to date, or Python could not start).
// Dropping them unfinished stops the child and removes its files.
class PlotsInProgress {
 public:
  PlotsInProgress(std::string kind, std::string dir);
  ~PlotsInProgress();
  PlotsInProgress(const PlotsInProgress&) = delete;
  PlotsInProgress& operator=(const PlotsInProgress&) = delete;
  // Waits for the child and returns what came of the plots (once; as make_plots, a failure's
  // last line written to `err`).
  PlotOutcome finish(std::ostream& err);

 private:
  std::string dir_, hash_;
  int pid_ = -1;
  bool up_to_date_ = false, finished_ = false;
};

// occsim plot DIR: plots a sweep (DIR/sweep.csv) or a run (DIR/channels.csv or .npz); returns the
// exit code (1 when the plotting tool is missing). Throws scenes::InputError for another folder.
int plot_directory(const std::string& dir, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
