#include "app/cli.h"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <sstream>

#include "app/body_report.h"
#include "app/compare_command.h"
#include "app/exit_codes.h"
#include "app/failure_report.h"
#include "app/guide_report.h"
#include "app/plot.h"
#include "app/run_command.h"
#include "app/settle_command.h"
#include "app/subject_loader.h"
#include "app/sweep.h"
#include "app/validate_command.h"
#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "scenes/builtin_subjects.h"
#include "scenes/input_error.h"
#include "scenes/occupant_model.h"
#include "scenes/scene.h"

namespace occsim::app {
namespace {

constexpr const char* kCommandLine = "command line";

struct BodyOptions {
  std::string model = "hanavan15";
  std::string subject;  // default p50 (hanavan15), m50 (huston17)
  std::string anthropometry_path;
  std::optional<double> stature_m;  // with mass_kg: a subject from stature and mass
  std::optional<double> mass_kg;
  std::string sex = "male";
  std::string posture = "guide_1";
  std::string format = "text";
  bool hanavan_units = false;
};

struct GuideOptions {
  std::string format = "text";
};

[[noreturn]] void bad_flag(const std::string& flag, const std::string& problem) {
  throw scenes::InputError({{kCommandLine, 0, flag, problem}});
}

// Returns the index of `value` in `allowed` (an array of names), or reports the flag's allowed
// values.
template <class Names>
std::size_t choice(const std::string& flag, const std::string& value, const Names& allowed) {
  std::string list;
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    if (value == allowed[i]) return i;
    list += (i ? ", " : "") + std::string(allowed[i]);
  }
  bad_flag(flag, "\"" + value + "\" is not allowed (allowed: " + list + ")");
}

void print_warnings(const scenes::AnthropometryFile& subject, std::ostream& err) {
  for (const scenes::Diagnostic& w : subject.warnings) err << w.to_string() << '\n';
}

std::string run_body(const BodyOptions& o, std::ostream& err) {
  const auto format = static_cast<BodyFormat>(
      choice("--format", o.format, std::array<const char*, 3>{"text", "json", "csv"}));
  if (o.stature_m.has_value() != o.mass_kg.has_value())
    bad_flag(o.stature_m ? "--mass-kg" : "--stature-m",
             "missing (required with " + std::string(o.stature_m ? "--stature-m" : "--mass-kg") +
                 ": a subject from stature and mass needs both)");
  const auto kind = static_cast<body::ModelKind>(
      choice("--model", o.model, std::array<const char*, 2>{"hanavan15", "huston17"}));
  choice("--sex", o.sex, std::array<const char*, 2>{"male", "female"});
  std::string subject_name;
  body::BodyModel model;
  if (kind == body::ModelKind::huston17) {
    scenes::OccupantSpec occupant;
    occupant.model = kind;
    occupant.subject = o.subject.empty() ? "m50" : o.subject;
    occupant.anthropometry = occupant.anthropometry_path = o.anthropometry_path;
    occupant.stature_m = o.stature_m;
    occupant.mass_kg = o.mass_kg;
    occupant.sex = o.sex;
    occupant.stature_given_at = {kCommandLine, 0, "--stature-m", ""};
    occupant.mass_given_at = {kCommandLine, 0, "--mass-kg", ""};
    if (!o.stature_m && o.anthropometry_path.empty() && !body::huston_table(occupant.subject) &&
        !scenes::builtin_subject(occupant.subject))
      bad_flag("--subject", "\"" + occupant.subject +
                                "\" is not a built-in subject of huston17 (allowed: " +
                                scenes::builtin_subject_list(kind) + ")");
    const body::HustonSubject h = scenes::huston_occupant(occupant, kCommandLine);
    subject_name = h.name;
    model = scenes::huston_model(h);
  } else {
    const scenes::AnthropometryFile subject =
        o.stature_m ? scenes::stature_mass_subject(
                          *o.stature_m, *o.mass_kg, o.sex, {kCommandLine, 0, "--stature-m", ""},
                          {kCommandLine, 0, "--mass-kg", ""}, {kCommandLine, 0, "--sex", ""})
                    : load_subject(o.subject.empty() ? "p50" : o.subject, o.anthropometry_path);
    print_warnings(subject, err);
    subject_name = subject.name;
    model = body::design_body(subject.anthropometry);
  }
  std::optional<body::Posture> posture = body::named_posture(o.posture, model);
  if (!posture)
    bad_flag("--posture", "\"" + o.posture +
                              "\" is not a named posture (allowed: guide_1 ... guide_31, naa_1 "
                              "... naa_7; `occsim postures` lists them)");
  std::ostringstream text;
  write_body_report(make_body_report(subject_name, std::move(model), *posture, o.hanavan_units),
                    format, text);
  return text.str();
}

std::string run_guide(const GuideOptions& o, std::ostream& err) {
  const auto format = static_cast<GuideFormat>(
      choice("--format", o.format, std::array<const char*, 2>{"text", "csv"}));
  std::vector<body::GuideSubject> subjects;
  for (const std::string& name : scenes::builtin_subject_names()) {
    const scenes::AnthropometryFile subject = *scenes::builtin_subject(name);
    print_warnings(subject, err);
    subjects.push_back({scenes::percentile_of(name), subject.anthropometry});
  }
  std::ostringstream text;
  write_guide(body::design_guide(subjects), format, text);
  return text.str();
}

std::string run_postures() {
  const body::BodyModel p50 = body::design_body(scenes::builtin_subject("p50")->anthropometry);
  std::ostringstream text;
  for (const std::string& name : body::posture_names())
    text << name << '\t' << body::named_posture(name, p50)->description << '\n';
  return text.str();
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"occsim: personalized articulated human-body physics (Hanavan's body model)",
               "occsim"};
  app.require_subcommand(1);

  BodyOptions body_options;
  CLI::App* body = app.add_subcommand(
      "body", "Print a subject's segments, joints and whole-body mass properties (SI)");
  body->add_option("--model", body_options.model,
                   "Body model: hanavan15 (default) or huston17 (docs/huston17.md)");
  auto* subject = body->add_option("--subject", body_options.subject,
                                   "Built-in composite subject: p5, p25, p50 (default), p75, p95; "
                                   "huston17 also m5, m50 (its default), m95, f5, f50, f95");
  auto* file = body->add_option("--anthropometry", body_options.anthropometry_path,
                                "Anthropometry file (TOML with units = \"in_lb\" or \"m_kg\")");
  subject->excludes(file);
  auto* stature = body->add_option("--stature-m", body_options.stature_m,
                                   "Stature (m): with --mass-kg, a subject scaled from the "
                                   "composites (docs/hanavan.md)");
  auto* mass = body->add_option("--mass-kg", body_options.mass_kg, "Body mass (kg), with --stature-m");
  body->add_option("--sex", body_options.sex,
                   "male (default) or female (huston17 only: Hanavan's composites are men)");
  for (CLI::Option* o : {stature, mass}) {
    o->excludes(subject);
    o->excludes(file);
  }
  body->add_option("--posture", body_options.posture,
                   "Named posture: guide_1..guide_31, naa_1..naa_7 (default guide_1)");
  body->add_option("--format", body_options.format, "text, json or csv (default text)");
  body->add_flag("--hanavan-units", body_options.hanavan_units,
                 "Also show segment data in Hanavan's inches, pounds and slugs");

  GuideOptions guide_options;
  CLI::App* guide = app.add_subcommand(
      "guide", "Print Hanavan's design guide: 31 positions x 5 composite subjects (Table IV)");
  guide->add_option("--format", guide_options.format, "text or csv (default text)");

  CLI::App* postures = app.add_subcommand("postures", "List the named postures");

  RunOptions run_options;
  CLI::App* run_cmd = app.add_subcommand(
      "run",
      "Simulate a scene file; write channels.csv, summary.json, scene.resolved.toml, run.log");
  run_cmd->add_option("scene", run_options.scene_path, "Scene file (TOML, docs/scenes.md)")
      ->required();
  run_cmd->add_option("--out", run_options.out_dir, "Run directory (default runs/<scene name>)");
  run_cmd
      ->add_option("--set", run_options.sets,
                   "Override a scene key, e.g. --set sim.duration_s=0.5 (repeatable)")
      ->take_last()
      ->allow_extra_args(false);
  bool no_render = false;
  run_cmd->add_flag("--no-render", no_render, "Do not draw frames/ (states.csv is still written)");
  run_cmd->add_flag("--video", run_options.video, "Also write animation.mp4 with ffmpeg");
  bool no_plot = false;
  run_cmd->add_flag("--no-plot", no_plot, "Do not draw plots/ (made when matplotlib is installed)");
  run_cmd
      ->add_option("--threads", run_options.threads,
                   "Threads to use: 2 or more write channels.csv while simulating (default: one "
                   "per core)")
      ->check(CLI::Range(1, 1024));

  SettleOptions settle_options;
  CLI::App* settle_cmd = app.add_subcommand(
      "settle", "Settle a scene's occupant and write the state runs start from "
                "(occupant.initial_state)");
  settle_cmd->add_option("scene", settle_options.scene_path, "Scene file")->required();
  settle_cmd->add_option("--out", settle_options.out_path,
                         "Settled-state file (default <scene name>.settled.toml)");
  settle_cmd->add_option("--set", settle_options.sets, "Override a scene key (repeatable)")
      ->take_last()
      ->allow_extra_args(false);

  RenderOptions render_options;
  CLI::App* render_cmd = app.add_subcommand(
      "render", "Re-render a finished run's frames from its states without simulating again");
  render_cmd->add_option("run_dir", render_options.run_dir, "Run directory of occsim run")
      ->required();
  render_cmd->add_option("--camera", render_options.camera,
                         "side, front, top, iso, follow, follow_side, follow_top or custom "
                         "(default: the scene's)");
  render_cmd->add_option("--width", render_options.width, "Frame width in pixels")
      ->check(CLI::Range(16, 7680));
  render_cmd->add_option("--height", render_options.height, "Frame height in pixels")
      ->check(CLI::Range(16, 4320));
  render_cmd->add_option("--fps", render_options.fps,
                         "Frames per simulated second (a divisor of the recorded rate)");
  render_cmd->add_flag("--video", render_options.video, "Also write animation.mp4 with ffmpeg");

  CompareOptions compare_options;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "Rate a run's channels against a test's records (ISO/TS 18571)");
  compare_cmd->add_option("run_dir", compare_options.run_dir, "Run directory of occsim run")
      ->required();
  compare_cmd
      ->add_option("reference", compare_options.reference,
                   "A CSV (time_s, then channels) or an ISO-MME data set (folder or .mme)")
      ->required();
  compare_cmd
      ->add_option("--channel", compare_options.channels,
                   "NAME=REF_NAME, a run channel and the reference's (repeatable; default: every "
                   "name both have); NAME=-REF_NAME rates against the reference negated")
      ->take_all();
  compare_cmd->add_option("--out", compare_options.out_dir, "Output folder (default RUN_DIR/compare)");
  compare_cmd->add_flag("!--no-plot", compare_options.plot, "Do not draw the overlay plots");

  ValidateOptions validate_options;
  CLI::App* validate_cmd =
      app.add_subcommand("validate",
                         "Run every validation case and rate the occupant against the human data "
                         "(docs/validation.md)");
  validate_cmd->add_option("--root", validate_options.root,
                           "occsim's source tree, holding scenes/validation and assets "
                           "(default: the working folder)");
  validate_cmd->add_option("--out", validate_options.out_dir,
                           "Output folder for validate.csv (default runs/validate)");
  validate_cmd->add_option("--set", validate_options.sets,
                           "Override a scene key in every case, e.g. --set occupant.model=huston17 "
                           "(repeatable)");
  validate_cmd->add_option("--case", validate_options.cases,
                           "Run only the cases of this name or starting so, e.g. --case forman "
                           "(repeatable; default: every case)");
  validate_cmd->add_flag("!--no-plot", validate_options.plot,
                         "Write the tables and report.md without plots and kinematic sequences");

  ExportOptions export_options;
  CLI::App* export_cmd =
      app.add_subcommand("export", "Write a finished run as an animated glTF binary (run.glb) "
                                   "or an ISO-MME data set");
  export_cmd->add_option("run_dir", export_options.run_dir, "Run directory of occsim run")
      ->required();
  export_cmd->add_option("--format", export_options.format, "glb (default) or isomme");
  export_cmd->add_option("--out", export_options.out_dir,
                         "isomme: the data set's folder (default RUN_DIR/isomme)");

  SweepOptions sweep_options;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Run a scene over swept values in parallel; write sweep.csv (resumable)");
  sweep_cmd->add_option("scene", sweep_options.scene_path, "Scene file");
  sweep_cmd
      ->add_option("--param", sweep_options.params,
                   "key=start:stop:step (inclusive) or key=a,b,c; several give the product")
      ->take_all();
  sweep_cmd->add_option("--jobs", sweep_options.jobs, "Cases run at once (default: one per core)")
      ->check(CLI::Range(1, 1024));
  sweep_cmd->add_option("--out", sweep_options.out_dir, "Sweep folder");
  sweep_cmd->add_option("--render", sweep_options.render, "none, first or all (default none)");
  sweep_cmd->add_option("--shard", sweep_options.shard, "I/N: run the I-th of N shares");
  sweep_cmd->add_option("--merge", sweep_options.merge_dir, "Assemble DIR/sweep.csv from shards");
  bool sweep_no_plot = false;
  sweep_cmd->add_flag("--no-plot", sweep_no_plot, "Do not draw plots/");

  std::string plot_dir;
  CLI::App* plot_cmd = app.add_subcommand(
      "plot", "Plot a run (time histories) or a sweep (criteria against the swept value)");
  plot_cmd->add_option("dir", plot_dir, "Run or sweep directory")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    err << "occsim: " << kCommandLine << ": " << e.what() << " (see occsim --help)\n";
    return kExitBadInput;
  }

  try {
    if (run_cmd->parsed()) {
      run_options.render = !no_render;
      run_options.plot = !no_plot;
      return run_scene(run_options, out, err);
    }
    if (export_cmd->parsed()) return export_run(export_options, out);
    if (compare_cmd->parsed()) return compare_run(compare_options, out, err);
    if (validate_cmd->parsed()) return validate_run(validate_options, out, err);
    if (settle_cmd->parsed()) return settle_scene(settle_options, out, err);
    if (sweep_cmd->parsed()) {
      sweep_options.plot = !sweep_no_plot;
      return run_sweep(sweep_options, out, err);
    }
    if (plot_cmd->parsed()) return plot_directory(plot_dir, out, err);
    if (render_cmd->parsed()) {
      if (!render_options.camera.empty())
        choice("--camera", render_options.camera, scenes::kCameraPresets);
      return render_run(render_options, out, err);
    }
    std::string result;
    if (body->parsed()) result = run_body(body_options, err);
    if (guide->parsed()) result = run_guide(guide_options, err);
    if (postures->parsed()) result = run_postures();
    out << result;
    return kExitOk;
  } catch (...) {
    return report_failure(std::current_exception(), err);
  }
}

int run_program_main(int argc, const char* const* argv) {
  try {
    const int code = run(argc, argv, std::cout, std::cerr);
    if (!std::cout.flush()) {
      std::cerr << "occsim: standard output: cannot write: " << std::strerror(errno) << '\n';
      return kExitOutputFailed;
    }
    return code;
  } catch (...) {
    return report_failure(std::current_exception(), std::cerr);
  }
}

}  // namespace occsim::app
