// The text of app/plot/occsim_plot.py, compiled in by CMake (plot_script.cpp in the build tree).
#pragma once

namespace occsim::app {

extern const char* const kPlotScript;

}  // namespace occsim::app
