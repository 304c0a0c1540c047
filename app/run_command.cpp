#include "app/run_command.h"

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/channels_csv.h"
#include "app/exit_codes.h"
#include "app/run_directory.h"
#include "engine/crash_report.h"
#include "engine/run_summary.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"
#include "scenes/scene_writer.h"

namespace occsim::app {
namespace {

std::string summary_json(const scenes::Scene& scene, const engine::RunResult& run,
                         const std::vector<engine::SummaryValue>& values, double wall_s) {
  nlohmann::ordered_json j;
  j["scene"] = scene.name;
  j["complete"] = run.complete;
  j["failure"] = run.complete ? nlohmann::ordered_json() : nlohmann::ordered_json(run.failure);
  j["sim_time_s"] = static_cast<double>(run.statistics.steps) * scene.sim.time_step_s;
  j["steps"] = run.statistics.steps;
  j["settle_steps"] = run.statistics.settle_steps;
  j["wall_time_s"] = wall_s;
  for (const engine::SummaryValue& v : values)
    j[v.name] = v.value ? nlohmann::ordered_json(*v.value) : nlohmann::ordered_json();
  return j.dump(2) + "\n";
}

std::string run_log(const RunOptions& o, const scenes::Scene& scene,
                    const scenes::AnthropometryFile& subject, const scenes::Assembly& a,
                    const engine::RunResult& run, double wall_s) {
  std::ostringstream log;
  log << "occsim run " << o.scene_path;
  for (const std::string& s : o.sets) log << " --set " << s;
  log << "\nscene: " << scene.name << " (" << scene.file << ")\n"
      << "subject: " << subject.name << ", " << a.model.mass_kg << " kg\n";
  for (const scenes::Diagnostic& w : subject.warnings) log << "warning: " << w.to_string() << '\n';
  log << "time step: " << scene.sim.time_step_s << " s, steps: " << run.statistics.steps
      << ", samples: " << run.channels.rows() << " x " << run.channels.names.size() << " channels\n"
      << "wall time: " << wall_s << " s ("
      << 1e6 * wall_s / static_cast<double>(std::max(1L, run.statistics.steps)) << " us per step)\n"
      << (run.complete ? std::string("complete") : "unstable: " + run.failure) << '\n';
  return log.str();
}

}  // namespace

int run_scene(const RunOptions& o, std::ostream& out, std::ostream& err) {
  const scenes::Scene scene = scenes::read_scene_file(o.scene_path, o.sets);
  const scenes::AnthropometryFile subject =
      scenes::occupant_anthropometry(scene.occupant, scene.file);
  for (const scenes::Diagnostic& w : subject.warnings) err << w.to_string() << '\n';
  std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);

  const auto start = std::chrono::steady_clock::now();
  engine::RunResult run = engine::simulate(*a->world, a->elements, a->settings);
  std::vector<engine::SummaryValue> values = engine::run_summary(run, a->motion);
  if (scene.output.crash) {
    const std::vector<engine::SummaryValue> crash = engine::add_crash_channels(run.channels);
    values.insert(values.end(), crash.begin(), crash.end());
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  RunDirectory dir(o.out_dir.empty() ? "runs/" + scene.name : o.out_dir);
  dir.write("channels.csv", channels_csv(run.channels));
  dir.write("summary.json", summary_json(scene, run, values, wall_s));
  dir.write("scene.resolved.toml", scenes::resolved_scene_toml(scene));
  dir.write("run.log", run_log(o, scene, subject, *a, run, wall_s));
  dir.commit();
  if (!run.complete) {
    err << "occsim: " << scene.file << ": simulation unstable: " << run.failure
        << "; outputs up to that instant are in " << dir.final_path().string() << '\n';
    return kExitUnstable;
  }
  out << dir.final_path().string() << ": " << run.statistics.steps << " steps in " << wall_s
      << " s\n";
  return kExitOk;
}

}  // namespace occsim::app
