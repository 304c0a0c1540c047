// Plots of runs and sweeps through matplotlib and Debian's Python (/usr/bin/python3; the first
// python3 on PATH may lack matplotlib), driven by occsim: app/plot/occsim_plot.py, compiled in.
#pragma once

#include <ostream>
#include <string>

namespace occsim::app {

// Returns true if /usr/bin/python3 can import matplotlib.
bool plotting_available();

// Writes DIR/plots/*.png for a run directory (kind "run") or a sweep directory (kind "sweep"),
// with the plotting tool available (plotting_available()); returns false and says why on `err`
// if the plot script fails.
bool make_plots(const std::string& kind, const std::string& dir, std::ostream& err);

// occsim plot DIR: plots a sweep (DIR/sweep.csv) or a run (DIR/channels.csv); returns the exit
// code (1 when the plotting tool is missing). Throws scenes::InputError for another folder.
int plot_directory(const std::string& dir, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
