#include "app/simulated_scene.h"

#include <chrono>

#include "app/output_memory.h"
#include "app/settled_start.h"
#include "engine/erect_stance.h"
#include "engine/maneuver_summary.h"
#include "engine/walking_ground.h"
#include "post/crash_report.h"
#include "post/head_response.h"
#include "scenes/occupant_model.h"
#include "scenes/tray.h"

namespace occsim::app {

SimulatedScene simulate_scene(scenes::Scene scene, const std::function<bool()>& stop_requested,
                              std::ostream& err, ChannelsCsvStream* csv) {
  SimulatedScene s;
  s.scene = std::move(scene);
  if (s.scene.occupant.model == body::ModelKind::huston17)
    s.subject.name = scenes::huston_occupant(s.scene.occupant, s.scene.file).name;
  else
    s.subject = scenes::occupant_anthropometry(s.scene.occupant, s.scene.file);
  for (const scenes::Diagnostic& w : s.subject.warnings) err << w.to_string() << '\n';
  // The simulation's wall time: from the assembled body's first step (settling included), through
  // post-processing.
  auto start = std::chrono::steady_clock::now();
  SettledRun r = simulate_settled(
      s.scene,
      [&](scenes::Assembly& a) {
        check_outputs_fit(s.scene, estimate_outputs(a, s.scene.output.crash), memory_limit_bytes());
        a.settings.stop_requested = stop_requested;
        if (csv)
          a.settings.sampled = [csv](const double* row, std::size_t columns) {
            csv->sampled(row, columns);
          };
        start = std::chrono::steady_clock::now();
      },
      err);
  s.assembly = std::move(r.assembly);
  s.run = std::move(r.run);
  s.settled_from = std::move(r.source);
  // A crash run reports its criteria; any other run its whole-body maneuver (docs/scenes.md).
  s.values = s.scene.output.crash ? post::add_crash_channels(s.run.channels)
                                  : engine::maneuver_summary(s.run, s.assembly->motion);
  // A head-neck validation run (T1 driven by a test's motion) reports the head as its records do.
  if (!s.scene.t1_motion.table.empty())
    for (SummaryValue& v : post::add_head_response_channels(s.run.channels))
      s.values.push_back(std::move(v));
  // A waiter's tray: the posture found and its moments (scenes/tray.h).
  if (s.assembly->tray)
    for (SummaryValue& v : scenes::tray_summary(*s.assembly->tray))
      s.values.push_back(std::move(v));
  // Feet held to the ground: the ground's reaction as Huston reports his lift (15.3).
  for (SummaryValue& v : engine::reaction_summary(s.run.channels, s.assembly->model))
    s.values.push_back(std::move(v));
  // A walker: the vertical forces at its hips, knees and ankles, and the stride's peaks (15.4).
  if (const engine::GaitTable& gait = s.scene.motion.gait; gait.stride_s > 0)
    for (SummaryValue& v : engine::add_walking_channels(s.run.channels, s.assembly->model, gait,
                                                        s.scene.sim.gravity_mps2.norm()))
      s.values.push_back(std::move(v));
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // channels.csv's formatter finishes its last rows while the post-processing above runs (it
  // formats copies of the rows; the channels widen meanwhile); what it takes longer is the
  // output's time, not the simulation's.
  if (csv) csv->finish();
  return s;
}

}  // namespace occsim::app
