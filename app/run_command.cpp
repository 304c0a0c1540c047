#include "app/run_command.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <future>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "app/channels_csv.h"
#include "app/channels_npz.h"
#include "app/exit_codes.h"
#include "app/gltf_run.h"
#include "app/interrupt.h"
#include "app/isomme_export.h"
#include "app/isomme_writer.h"
#include "app/plot.h"
#include "app/run_channels.h"
#include "app/run_directory.h"
#include "app/run_log.h"
#include "app/run_painter.h"
#include "app/simulated_scene.h"
#include "app/states_file.h"
#include "app/video.h"
#include "body/hanavan_design.h"
#include "io/output_error.h"
#include "render/gltf_export.h"
#include "scenes/assembly.h"
#include "scenes/occupant_model.h"
#include "scenes/scene_file.h"
#include "scenes/scene_writer.h"
#include "scenes/text_file.h"
#include "scenes/toml_reader.h"

namespace occsim::app {
namespace {

std::string summary_json(const scenes::Scene& scene, const engine::RunResult& run,
                         const std::vector<SummaryValue>& values, double wall_s) {
  nlohmann::ordered_json j;
  j["scene"] = scene.name;
  j["complete"] = run.complete;
  j["failure"] = run.complete ? nlohmann::ordered_json() : nlohmann::ordered_json(run.failure);
  j["sim_time_s"] = static_cast<double>(run.statistics.steps) * scene.sim.time_step_s;
  j["steps"] = run.statistics.steps;
  j["settle_steps"] = run.statistics.settle_steps;
  j["wall_time_s"] = wall_s;
  for (const SummaryValue& v : values)
    j[v.name] = v.value ? nlohmann::ordered_json(*v.value) : nlohmann::ordered_json();
  return j.dump(2) + "\n";
}

// Runs `main` on this thread and the `beside` steps, in order, on a second one (a step's failure
// ends that thread); rethrows the failure that running beside[0], main and the rest of beside one
// after another would have met first.
void write_beside(const std::function<void()>& main,
                  const std::vector<std::function<void()>>& beside) {
  std::size_t failed_step = beside.size();
  std::future<void> second = std::async(std::launch::async, [&] {
    for (failed_step = 0; failed_step < beside.size(); ++failed_step) beside[failed_step]();
  });
  std::exception_ptr failure;
  try {
    main();
  } catch (...) {
    failure = std::current_exception();
  }
  try {
    second.get();
  } catch (...) {
    if (failed_step == 0 || !failure) failure = std::current_exception();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

int run_scene(const RunOptions& o, std::ostream& out, std::ostream& err) {
  scenes::Scene read = scenes::read_scene_file(o.scene_path, o.sets);
  // Mesh files are read before simulating: one assimp cannot read is bad input up front.
  const std::vector<render::Mesh> mesh_assets = load_scene_meshes(read);
  // The run's folder is made before simulating, so that one that cannot be written fails now,
  // not after the simulation.
  RunDirectory dir(o.out_dir.empty() ? "runs/" + read.name : o.out_dir);
  // channels.csv formatted as the rows come, on a second thread, if the run has one.
  const unsigned threads =
      o.threads > 0 ? static_cast<unsigned>(o.threads) : std::thread::hardware_concurrency();
  const bool npz = read.channels_format == "npz";
  std::optional<ChannelsCsvStream> streamed;
  const CsvPrecision precision = csv_precision(read.channels_csv_precision);
  if (threads >= 2 && !npz) streamed.emplace(precision);
  SimulatedScene simulated =
      simulate_scene(std::move(read), interrupt_requested, err, streamed ? &*streamed : nullptr);
  throw_if_interrupted();
  const scenes::Scene& scene = simulated.scene;
  const scenes::Assembly* a = simulated.assembly.get();
  engine::RunResult& run = simulated.run;
  const std::vector<SummaryValue>& values = simulated.values;
  const double wall_s = simulated.wall_s;

  const bool draws_frames = o.render && scene.render.enabled;
  const auto write_channels = [&] {
    if (npz) {
      ChannelsNpzPieces pieces(run.channels);
      dir.write("channels.npz", [&] { return pieces.next(); });
    } else if (streamed) {
      dir.write("channels.csv", [&] { return streamed->next(run.channels); });
    } else {
      ChannelsCsvPieces pieces(run.channels, precision);
      dir.write("channels.csv", [&] { return pieces.next(); });
    }
  };
  const auto write_states = [&] {
    if (npz)
      dir.write("states.npz", states_npz(a->articulation, run.poses));
    else
      dir.write("states.csv", states_csv(a->articulation, run.poses));
  };
  const auto write_summary = [&] {
    dir.write("summary.json", summary_json(scene, run, values, wall_s));
  };
  const auto write_record = [&] {
    dir.write("scene.resolved.toml", scenes::resolved_scene_toml(scene));
    dir.write("run.log", run_log(o.scene_path, o.sets, scene, simulated.subject, *a, run, wall_s,
                                 simulated.settled_from));
  };
  // Without frames, the states, summary.json, the resolved scene and run.log are written on a
  // second thread while this one writes the channels (frontal_belted: 6 ms of them beside 11 ms
  // of channels.csv, 2 beside 6 of channels.npz). Beside frames, which take seconds, they would
  // not count, and a thread started before OSMesa is loaded made LeakSanitizer's tracer crash at
  // the exit of a checked test process.
  const bool beside = threads >= 2 && !draws_frames;
  if (beside)
    write_beside(write_channels, {write_states, write_summary, write_record});
  else {
    write_states();
    write_channels();
    write_summary();
  }
  // The plots (Python, one core, frontal_belted's 1.3 s) are drawn from the channels and the
  // summary while the frames are (llvmpipe and the PNG encoders, 4.5 s of processor time over
  // both cores): the main job 3.7 to 2.9 s on 2 cores.
  std::optional<PlotsInProgress> plots;
  if (o.plot) plots.emplace("run", dir.temporary_path().string());
  int frames = 0;
  if (draws_frames) {
    try {
      frames = render_frames(scene, mesh_assets, a->model, a->articulation, run.poses,
                             (dir.temporary_path() / "frames").string(), scene.render.width,
                             scene.render.height, scene.render.camera);
    } catch (const io::OutputError& e) {
      throw dir.shown_as_final(e);
    }
  }
  if (!beside) write_record();
  if (scene.isomme) {
    try {
      write_isomme(isomme_data_set(scene, run.channels, values), dir.temporary_path() / "isomme");
    } catch (const io::OutputError& e) {
      throw dir.shown_as_final(e);
    }
  }
  if (plots) plots->finish(err);
  throw_if_interrupted();
  dir.commit();
  if (o.video && frames > 0) write_video(dir.final_path().string(), err);
  if (!run.complete) {
    err << "occsim: " << scene.file << ": simulation unstable: " << run.failure
        << "; outputs up to that instant are in " << dir.final_path().string() << '\n';
    return kExitUnstable;
  }
  out << dir.final_path().string() << ": " << run.statistics.steps << " steps in " << wall_s
      << " s, " << frames << " frames\n";
  return kExitOk;
}

namespace {

// A finished run read back: its resolved scene, body and states.
struct FinishedRun {
  scenes::Scene scene;
  body::BodyModel model;
  engine::Articulation articulation;
  std::vector<engine::PoseFrame> poses;
};

FinishedRun read_finished_run(const std::filesystem::path& dir) {
  const std::string scene_path = (dir / "scene.resolved.toml").string();
  for (const std::string& p : {scene_path, states_path(dir.string())})
    if (!std::filesystem::exists(p))
      throw scenes::InputError({{p, 0, "file",
                                 "is missing (allowed: a run directory written by "
                                 "occsim run)"}});
  FinishedRun r;
  r.scene = scenes::read_scene_file(scene_path, {});
  r.model = scenes::occupant_model(r.scene.occupant, r.scene.file);
  r.articulation = engine::full_body_articulation(r.model);
  r.poses = read_run_states(dir.string(), r.articulation, drawn_point_count(r.scene));
  return r;
}

}  // namespace

// occsim export --format isomme: the run's channels and summary.json as a data set.
int export_isomme(const ExportOptions& o, std::ostream& out) {
  const std::filesystem::path dir(o.run_dir);
  const std::string scene_path = (dir / "scene.resolved.toml").string();
  const std::string summary_path = (dir / "summary.json").string();
  const scenes::Scene scene = scenes::read_scene_file(scene_path, {});
  const Channels channels = read_run_channels(o.run_dir);
  std::vector<SummaryValue> summary;
  const nlohmann::json json = nlohmann::json::parse(
      scenes::read_input_file(summary_path, "a summary.json written by occsim run"), nullptr,
      false);
  if (!json.is_object())
    throw scenes::InputError({{summary_path, 0, "summary",
                               "is not a JSON object (allowed: a "
                               "summary.json of occsim run)"}});
  for (const auto& [key, value] : json.items())
    if (value.is_number()) summary.push_back({key, value.get<double>()});
  const scenes::isomme::DataSet set = isomme_data_set(scene, channels, summary);
  const std::filesystem::path folder =
      o.out_dir.empty() ? dir / "isomme" : std::filesystem::path(o.out_dir);
  write_isomme(set, folder);
  out << (folder / (set.test_number + ".mme")).string() << ": " << set.channels.size()
      << " channels\n";
  return kExitOk;
}

int export_run(const ExportOptions& o, std::ostream& out) {
  if (o.format == "isomme") return export_isomme(o, out);
  if (o.format != "glb")
    throw scenes::InputError({{"command line", 0, "--format",
                               "\"" + o.format + "\" is not allowed (allowed: glb, isomme)"}});
  const FinishedRun r = read_finished_run(o.run_dir);
  if (r.poses.empty())
    throw scenes::InputError({{states_path(o.run_dir), 0, "states",
                               "has no recorded state (allowed: a run of occsim run)"}});
  const GltfRun g = gltf_run(
      run_scenery(r.scene, load_scene_meshes(r.scene), r.model, r.articulation, r.poses.front()),
      r.poses);
  const std::string path = (std::filesystem::path(o.run_dir) / "run.glb").string();
  render::export_glb(path, g.materials, g.parts, g.times_s);
  out << path << ": " << g.parts.size() << " parts, " << g.materials.size() << " materials, "
      << g.times_s.size() << " keys\n";
  return kExitOk;
}

int render_run(const RenderOptions& o, std::ostream& out, std::ostream& err) {
  const std::filesystem::path dir(o.run_dir);
  FinishedRun run = read_finished_run(dir);
  const scenes::Scene& scene = run.scene;
  const body::BodyModel& model = run.model;
  const engine::Articulation& a = run.articulation;
  std::vector<engine::PoseFrame>& poses = run.poses;
  if (o.fps > 0) {
    const double recorded = scene.render.fps;
    const double every = recorded / o.fps;
    if (o.fps > recorded || std::abs(every - std::round(every)) > 1e-9)
      throw scenes::InputError(
          {{"command line", 0, "--fps",
            scenes::number_text(o.fps) + " frames/s does not divide the recorded " +
                scenes::number_text(recorded) + " (allowed: " + scenes::number_text(recorded) +
                " / n for a whole number n)"}});
    std::vector<engine::PoseFrame> kept;
    for (std::size_t i = 0; i < poses.size(); i += static_cast<std::size_t>(std::lround(every)))
      kept.push_back(poses[i]);
    poses = std::move(kept);
  }
  const std::vector<render::Mesh> mesh_assets = load_scene_meshes(scene);
  RunDirectory frames_dir(dir / "frames");
  int frames = 0;
  try {
    frames = render_frames(
        scene, mesh_assets, model, a, poses, frames_dir.temporary_path().string(),
        o.width > 0 ? o.width : scene.render.width, o.height > 0 ? o.height : scene.render.height,
        o.camera.empty() ? scene.render.camera : o.camera);
  } catch (const io::OutputError& e) {
    throw frames_dir.shown_as_final(e);
  }
  frames_dir.commit();
  out << frames_dir.final_path().string() << ": " << frames << " frames\n";
  if (o.video) write_video(dir.string(), err);
  return kExitOk;
}

}  // namespace occsim::app
