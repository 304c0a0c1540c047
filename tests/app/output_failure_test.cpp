// File-system failures and resource limits, driven through the real program as a user meets
// them. Every failure to write ends with one line naming the path and the operating system's
// reason, exit code 4 (kExitOutputFailed), no unfinished (.partial-*) files, and an earlier
// complete run kept byte for byte. The failures are real where the OS makes them for any user (a
// file-size limit, which is how a full disk looks to the program; a path under a regular file; a
// folder removed meanwhile; /dev/full), and so is a read-only folder when the test does not run
// as root; root may write anywhere, so there the read-only folder is simulated by the injected
// failure of io/output_file.h (OCCSIM_FAIL_WRITE), which fails where the OS would, with EACCES.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/exit_codes.h"
#include "app/failure_report.h"
#include "app/output_memory.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"
#include "tests/app/cli_runner.h"
#include "tests/app/program_runner.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;

const std::string kBelted = std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml";
constexpr const char* kRemoved = "; unfinished outputs removed, earlier results untouched\n";

// Returns every file below `dir` with its contents, keyed by relative path.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = test::read_text(e.path());
  return files;
}

// Returns the paths below `dir` named as unfinished (NAME.partial-PID).
std::vector<std::string> unfinished_below(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (test::is_partial(e.path())) found.push_back(e.path().string());
  return found;
}

// Writes a short complete run (10 ms of crash, 64 x 36 frames, and its run.glb) to `out`
// in-process: the earlier result a failed rerun must leave as it was.
void earlier_run(const fs::path& out) {
  REQUIRE(test::occsim_cli({"run", kBelted, "--out", out.string(), "--no-plot", "--set",
                            "sim.duration_s=0.01", "--set", "render.width=64", "--set",
                            "render.height=36"})
              .code == app::kExitOk);
  REQUIRE(test::occsim_cli({"export", out.string()}).code == app::kExitOk);
}

// Runs occsim with `setup`; its standard error goes to a file beside `scratch`.
test::ProgramResult occsim(const std::vector<std::string>& args, const fs::path& scratch,
                           const test::ProgramSetup& setup = {}) {
  return test::run_occsim(args, setup, scratch.string() + ".stderr");
}

// Checks that a failure was reported as exactly one line starting with `start` (the path and
// what could not be done), ending with `end` (the OS's reason) and the note on what was kept.
void check_one_line(const test::ProgramResult& r, const std::string& start,
                    const std::string& end) {
  CAPTURE(r.err);
  CHECK(r.exit_code == app::kExitOutputFailed);
  CHECK(test::lines(r.err).size() == 1);
  CHECK(r.err.rfind(start, 0) == 0);
  const std::string tail = end + kRemoved;
  CHECK(r.err.size() >= tail.size());
  CHECK(r.err.compare(r.err.size() - std::min(tail.size(), r.err.size()), tail.size(), tail) == 0);
}

TEST_CASE("a folder, a device or an empty file given as a scene or a subject is bad input") {
  const fs::path dir = test::scratch_dir("input_kinds");
  const std::string folder = (dir / "folder.toml").string();
  const std::string empty = (dir / "empty.toml").string();
  fs::create_directories(folder);
  test::write_text(empty, "");
  const std::string out = (dir / "out").string();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"run", folder, "--out", out}, folder + ": file: is a folder (allowed: a readable TOML file)\n"},
      {{"run", empty, "--out", out}, empty + ": file: is empty (allowed: a readable TOML file)\n"},
      {{"run", "/dev/null", "--out", out},
       "/dev/null: file: is a device or other special file (allowed: a readable TOML file)\n"},
      {{"run", "/dev/zero", "--out", out},
       "/dev/zero: file: is a device or other special file (allowed: a readable TOML file)\n"},
      {{"body", "--anthropometry", folder},
       folder + ": file: is a folder (allowed: a readable TOML file)\n"},
      {{"body", "--anthropometry", empty},
       empty + ": file: is empty (allowed: a readable TOML file)\n"},
      {{"body", "--anthropometry", "/dev/zero"},
       "/dev/zero: file: is a device or other special file (allowed: a readable TOML file)\n"},
      {{"sweep", folder, "--param", "pulse.speed_kmh=20", "--out", out},
       folder + ": file: is a folder (allowed: a readable TOML file)\n"},
      {{"render", folder}, folder + "/scene.resolved.toml: file: is missing (allowed: a run "
                                    "directory written by occsim run)\n"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args.front());
    CAPTURE(c.args[1]);
    const test::Result r = test::occsim_cli(c.args);
    CHECK(r.code == app::kExitBadInput);
    CHECK(r.out.empty());
    CHECK(r.err == c.message);
    CHECK(!fs::exists(out));
  }
}

TEST_CASE("an output folder under a regular file: run and sweep name the path, exit 4") {
  const fs::path dir = test::scratch_dir("under_file");
  const fs::path file = dir / "afile";
  test::write_text(file, "a regular file\n");
  const std::string run_out = (file / "x").string();
  check_one_line(occsim({"run", kBelted, "--out", run_out, "--no-plot", "--set",
                         "sim.duration_s=0.01"},
                        dir),
                 "occsim: " + run_out + ": cannot create the folder", ": Not a directory");
  const std::string sweep_out = (file / "sweep").string();
  check_one_line(occsim({"sweep", kBelted, "--param", "pulse.speed_kmh=20", "--out", sweep_out,
                         "--no-plot"},
                        dir),
                 "occsim: " + sweep_out + "/cases: cannot create the folder", ": Not a directory");
  CHECK(test::read_text(file) == "a regular file\n");
  CHECK(unfinished_below(dir).empty());
}

TEST_CASE("a file-size limit (a full disk) fails run, render, export and sweep, keeping earlier "
          "results") {
  const fs::path dir = test::scratch_dir("file_size");
  const fs::path prior = dir / "prior";
  earlier_run(prior);
  const std::map<std::string, std::string> before = snapshot(prior);
  // 64 KiB: more than the stderr line, far less than 50 ms of channels.csv (about 3.9 MB: 501
  // rows x 403 columns x 19.4 bytes), a 1280 x 720 frame or a run.glb (both above 100 KB).
  test::ProgramSetup limited;
  limited.file_size_limit_bytes = 64 * 1024;
  const std::string p = prior.string();

  SUBCASE("run") {
    check_one_line(occsim({"run", kBelted, "--out", p, "--no-plot", "--no-render", "--set",
                           "sim.duration_s=0.05"},
                          dir, limited),
                   "occsim: " + p + "/", ": cannot write: File too large");
  }
  SUBCASE("render") {
    check_one_line(occsim({"render", p, "--width", "1280", "--height", "720"}, dir, limited),
                   "occsim: " + p + "/frames/frame_00000.png: cannot write: File too large",
                   "File too large");
  }
  SUBCASE("export") {
    check_one_line(occsim({"export", p}, dir, limited),
                   "occsim: " + p + "/run.glb: cannot write: File too large", "File too large");
  }
  SUBCASE("sweep: the first case that cannot write stops it") {
    const fs::path sweep = dir / "sweep";
    const test::ProgramResult r =
        occsim({"sweep", kBelted, "--param", "sim.duration_s=0.05", "--param",
                "pulse.speed_kmh=20,30", "--jobs", "1", "--out", sweep.string(), "--no-plot"},
               dir, limited);
    CAPTURE(r.err);
    CHECK(r.exit_code == app::kExitOutputFailed);
    const std::vector<std::string> lines = test::lines(r.err);
    REQUIRE(!lines.empty());
    CHECK(lines.back().rfind("occsim sweep: case ", 0) == 0);
    CHECK(lines.back().find("/cases/") != std::string::npos);
    CHECK(lines.back().find(": cannot write: File too large; sweep stopped, complete cases kept "
                            "(rerun the same command to finish it)") != std::string::npos);
    CHECK(!fs::exists(sweep / "sweep.csv"));
  }
  CHECK(snapshot(prior) == before);
  CHECK(unfinished_below(dir).empty());
}

TEST_CASE("a read-only folder fails run, render, export and sweep with Permission denied") {
  const fs::path dir = test::scratch_dir("read_only");
  const fs::path ro = dir / "ro";
  const fs::path prior = ro / "prior";
  earlier_run(prior);
  const std::map<std::string, std::string> before = snapshot(prior);
  test::ProgramSetup setup;
  const bool root = ::geteuid() == 0;
  if (root)
    setup.environment.push_back("OCCSIM_FAIL_WRITE=ro");
  else
    for (const fs::path& p : {prior, ro}) fs::permissions(p, fs::perms::owner_write, fs::perm_options::remove);
  // As root the reason carries the note that it is injected.
  const std::string denied =
      std::string(root ? " (failure injected by OCCSIM_FAIL_WRITE)" : "") + ": Permission denied";
  const std::string p = prior.string();

  const test::ProgramResult run = occsim(
      {"run", kBelted, "--out", p, "--no-plot", "--set", "sim.duration_s=0.01"}, dir, setup);
  check_one_line(run, "occsim: " + p + ": cannot create the folder" + denied, denied);
  const test::ProgramResult render = occsim({"render", p}, dir, setup);
  check_one_line(render, "occsim: " + p + "/frames: cannot create the folder" + denied, denied);
  const test::ProgramResult glb = occsim({"export", p}, dir, setup);
  check_one_line(glb, "occsim: " + p + "/run.glb: cannot write" + denied, denied);
  const std::string sweep = (ro / "sweep").string();
  const test::ProgramResult swept =
      occsim({"sweep", kBelted, "--param", "pulse.speed_kmh=20", "--out", sweep, "--no-plot"},
             dir, setup);
  check_one_line(swept, "occsim: " + sweep + "/cases: cannot create the folder" + denied, denied);

  for (const fs::path& q : {ro, prior}) fs::permissions(q, fs::perms::owner_write, fs::perm_options::add);
  CHECK(snapshot(prior) == before);
  CHECK(unfinished_below(dir).empty());
}

TEST_CASE("a run folder removed while the run simulates ends with exit 4 naming the file") {
  const fs::path dir = test::scratch_dir("removed");
  const fs::path out = dir / "run";
  const pid_t pid = test::start_occsim({"run", kBelted, "--out", out.string(), "--no-plot",
                                        "--no-render", "--set", "sim.duration_s=0.3"},
                                       (dir.string() + ".stderr"));
  REQUIRE(pid > 0);
  // The run's folder is made before it simulates (0.3 s of crash: seconds of computing).
  REQUIRE(test::wait_until([&] { return !test::partial_folders(dir).empty(); }, 60));
  for (const fs::path& p : test::partial_folders(dir)) fs::remove_all(p);
  const int status = test::wait_for_exit(pid);
  const std::string err = test::read_text(dir.string() + ".stderr");
  CAPTURE(err);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == app::kExitOutputFailed);
  CHECK(err == "occsim: " + out.string() + "/states.csv: cannot write: No such file or directory" +
                   kRemoved);
  CHECK(fs::is_empty(dir));
}

TEST_CASE("standard output that cannot be written (/dev/full) is an output failure") {
  const fs::path dir = test::scratch_dir("stdout_full");
  test::ProgramSetup full;
  full.stdout_path = "/dev/full";
  const test::ProgramResult r = occsim({"guide"}, dir, full);
  CHECK(r.exit_code == app::kExitOutputFailed);
  CHECK(r.err == "occsim: standard output: cannot write: No space left on device\n");
}

TEST_CASE("outputs that would not fit in memory are refused before the run, with estimate and "
          "limit") {
  // The estimate is the law of app/output_memory.h, checked here against its terms: 0.1 s of
  // frontal_belted (10 kHz samples, render.fps poses, the crash group on).
  const scenes::Scene scene = scenes::read_scene_file(kBelted, {"sim.duration_s=0.1"});
  const std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  const app::OutputEstimate e = app::estimate_outputs(*a, true);
  CHECK(e.samples == doctest::Approx(0.1 * scene.sim.sample_rate_hz + 1));
  CHECK(e.poses == doctest::Approx(0.1 * scene.render.fps + 1));
  CHECK(e.channels > 300);  // 15 segments' kinematics, loads, contacts, belts, sensors
  // Per pose 15 segments' positions and orientations and the 9 belt points' positions.
  CHECK(e.bytes == doctest::Approx(e.samples * e.channels * 38 +
                                   e.poses * (15 * 7 + 9 * 3) * (8 + app::kCsvBytesPerValue)));
  CHECK_NOTHROW(app::check_outputs_fit(scene, e, e.bytes));
  CHECK_THROWS_WITH_AS(app::check_outputs_fit(scene, e, e.bytes / 2),
                       doctest::Contains(("the outputs would take about " +
                                          app::bytes_text(e.bytes) + " of memory")
                                             .c_str()),
                       scenes::InputError);

  // An hour at 100 kHz: terabytes, on any machine; refused before settling, with nothing written.
  const fs::path dir = test::scratch_dir("memory");
  const test::Result r = test::occsim_cli(
      {"run", kBelted, "--out", (dir / "run").string(), "--set", "sim.duration_s=3600", "--set",
       "sim.time_step_s=1e-5", "--set", "sim.sample_rate_hz=100000"});
  CAPTURE(r.err);
  CHECK(r.code == app::kExitBadInput);
  CHECK(r.err.rfind("command line: --set sim.duration_s: 3600 s: the outputs would take about ",
                    0) == 0);
  CHECK(r.err.find(" TiB of memory (360000001 samples x ") != std::string::npos);
  CHECK(r.err.find("more than the " + app::bytes_text(app::memory_limit_bytes()) +
                   " this process may use") != std::string::npos);
  CHECK(fs::is_empty(dir));
}

TEST_CASE("every failure maps to its documented exit code and one line") {
  std::ostringstream err;
  CHECK(app::report_failure(std::make_exception_ptr(std::bad_alloc()), err) == app::kExitFailed);
  CHECK(app::report_failure(std::make_exception_ptr(std::logic_error("x")), err) ==
        app::kExitFailed);
  CHECK(app::report_failure(std::make_exception_ptr(fs::filesystem_error(
                                "rename", fs::path("a/b"),
                                std::make_error_code(std::errc::no_space_on_device))),
                            err) == app::kExitOutputFailed);
  CHECK(app::report_failure(std::make_exception_ptr(42), err) == app::kExitFailed);
  CHECK(err.str() ==
        std::string("occsim: out of memory; unfinished outputs removed, earlier results untouched "
                    "(a shorter sim.duration_s or a lower sim.sample_rate_hz needs less)\n") +
            "occsim: cannot go on: x" + kRemoved + "occsim: a/b: No space left on device" +
            kRemoved + "occsim: cannot go on: an unknown exception (a bug)" + kRemoved);
}

TEST_CASE("an exception escaping a thread reaches the last-resort handler: one line, exit 5") {
  const fs::path dir = test::scratch_dir("last_resort");
  const std::string err_path = (dir / "stderr").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(err_path.c_str(), "w", stderr);
    app::install_last_resort_handler();
    std::thread([] { throw std::runtime_error("thrown on a worker thread"); }).join();
    std::_Exit(0);  // not reached: the exception ends the process through the handler
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status));  // not SIGABRT
  CHECK(WEXITSTATUS(status) == app::kExitFailed);
  CHECK(test::read_text(err_path) ==
        "occsim: cannot go on: thrown on a worker thread; earlier results untouched (a "
        "FOLDER.partial-PID left is removed by the next run to FOLDER)\n");
}

}  // namespace
}  // namespace occsim
