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
  bool render = true;             // draw frames/ (unless render.enabled = false)
  bool video = false;             // also encode animation.mp4 with ffmpeg
  bool plot = true;               // plots/ when matplotlib is installed
  // Threads the run may use: 2 or more formats channels.csv on a second thread while it
  // simulates; 0 is one per core (occsim sweep gives its cases their share of the cores).
  int threads = 0;
};

struct RenderOptions {
  std::string run_dir;
  std::string camera;  // empty: the scene's render.camera
  int width = 0;       // 0: the scene's
  int height = 0;
  double fps = 0;      // 0: every recorded state
  bool video = false;  // also encode animation.mp4 with ffmpeg
};

// Runs the scene; returns kExitOk, or kExitUnstable when the simulation blew up (outputs up to
// that instant are still written). Throws scenes::InputError for bad input, before any output.
int run_scene(const RunOptions& options, std::ostream& out, std::ostream& err);

struct ExportOptions {
  std::string run_dir;
  std::string format = "glb";  // or "isomme"
  std::string out_dir;         // isomme: the data set's folder (default RUN_DIR/isomme)
};

// Writes RUN_DIR/run.glb (format glb): the body's segment meshes with one animation track per
// segment, from the run's states; or the run as an ISO-MME data set (format isomme,
// app/isomme_export.h). Throws scenes::InputError for a missing or bad run directory.
int export_run(const ExportOptions& options, std::ostream& out);

// Re-renders a finished run's frames from its scene.resolved.toml and states.csv, replacing
// RUN_DIR/frames as a whole. Throws scenes::InputError for a missing or bad run directory.
int render_run(const RenderOptions& options, std::ostream& out, std::ostream& err);

}  // namespace occsim::app
