// A scene simulated as occsim run simulates it, with nothing written: assembled, started from
// the scene's occupant.initial_state, the settle cache or its own settling (app/settled_start.h),
// run, and post-processed: a crash run's J211 channels and criteria, another run's maneuver.
// occsim run writes it out (app/run_command.h); the Python module hands it over as it is.
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "app/channels_csv_stream.h"
#include "channels/summary_value.h"
#include "engine/simulation.h"
#include "scenes/anthropometry_file.h"
#include "scenes/assembly.h"
#include "scenes/scene.h"

namespace occsim::app {

struct SimulatedScene {
  scenes::Scene scene;
  scenes::AnthropometryFile subject;
  std::unique_ptr<scenes::Assembly> assembly;
  engine::RunResult run;             // channels with the crash channels added
  std::vector<SummaryValue> values;  // the crash criteria, or the maneuver's results
  double wall_s = 0;                 // simulating and post-processing, s
  std::string settled_from;          // run.log's line on where the settling came from
};

// Returns the scene simulated; warnings (subject, settle cache) go to `err`; the run stops early
// when `stop_requested` says so; `csv`, if given, takes every row as it is recorded and is
// finished before post-processing. Throws scenes::InputError for a scene that cannot be
// assembled or whose outputs would not fit in memory.
SimulatedScene simulate_scene(scenes::Scene scene, const std::function<bool()>& stop_requested,
                              std::ostream& err, ChannelsCsvStream* csv = nullptr);

}  // namespace occsim::app
