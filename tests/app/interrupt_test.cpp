// Outputs survive interruption: SIGINT and SIGTERM unwind a run or a sweep, removing what was
// unfinished; SIGKILL leaves only a folder named as unfinished, which the next run removes.
// Nothing truncated is ever presented under a finished name.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "app/exit_codes.h"
#include "tests/app/cli_runner.h"
#include "tests/app/program_runner.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;

const std::string kBelted = std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml";

fs::path scratch(const std::string& name) { return test::scratch_dir("interrupt_" + name); }

using test::partial_folders;

// Returns the number of PNG frames in the unfinished folders in `dir` (a run's, with its frames/
// inside, or occsim render's frames.partial-PID).
std::size_t unfinished_frames(const fs::path& dir) {
  std::size_t n = 0;
  for (const fs::path& p : partial_folders(dir))
    for (const auto& e : fs::recursive_directory_iterator(p)) n += e.path().extension() == ".png";
  return n;
}

// Returns true if a file is a whole PNG: the signature first and the IEND chunk last.
bool whole_png(const fs::path& p) {
  const std::string bytes = test::read_text(p);
  const std::string signature = "\x89PNG\r\n\x1a\n";
  const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return bytes.size() > signature.size() + iend.size() && bytes.rfind(signature, 0) == 0 &&
         bytes.compare(bytes.size() - iend.size(), iend.size(), iend) == 0;
}

// Returns the exit code of a process that exited (-1 if a signal ended it).
int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

// Writes a short complete run (10 ms of crash) to `out`, as the earlier result that an
// interrupted rerun must leave untouched. In a process of its own: a test process that drew
// frames keeps Mesa's threads to its end, where LeakSanitizer's check must stop them all (its
// tracer crashed on them once in CI).
void earlier_run(const fs::path& out) {
  const pid_t pid = test::start_occsim(
      {"run", kBelted, "--out", out.string(), "--no-plot", "--set", "sim.duration_s=0.01"});
  REQUIRE(pid > 0);
  REQUIRE(exit_code(test::wait_for_exit(pid)) == app::kExitOk);
}

TEST_CASE("SIGINT during the simulation exits with 130 and writes nothing") {
  const fs::path dir = scratch("sigint");
  const fs::path log = scratch("sigint_log") / "stderr.txt";
  // 20 s of simulated time take about 4 s (20 us per step): 1 s in, the run is mid-simulation.
  const pid_t pid = test::start_occsim({"run", kBelted, "--out", (dir / "belted").string(),
                                        "--no-plot", "--set", "sim.duration_s=20"},
                                       log.string());
  REQUIRE(pid > 0);
  // The unfinished run folder exists while it simulates (made first, so that an unwritable one
  // fails before the simulation); the signal must remove it. Once it is there (after parsing
  // and assembly: longer in the sanitizer build), 1 s more puts the run mid-simulation.
  const bool simulating = test::wait_until([&] { return partial_folders(dir).size() == 1; }, 60);
  if (!simulating) ::kill(pid, SIGKILL);
  REQUIRE(simulating);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ::kill(pid, SIGINT);
  const auto sent = std::chrono::steady_clock::now();
  const int status = test::wait_for_exit(pid);
  const double stop_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  CHECK(exit_code(status) == 128 + SIGINT);
  // The run polls every millisecond of simulated time (10 steps): it stops well within 2 s even
  // in the sanitizer build.
  CHECK(stop_s < 2);
  CHECK(fs::is_empty(dir));
  CHECK(test::read_text(log).find("interrupted by SIGINT") != std::string::npos);
}

TEST_CASE("SIGTERM while frames are written keeps the earlier run whole and removes the new one") {
  const fs::path dir = scratch("sigterm");
  const fs::path out = dir / "belted";
  earlier_run(out);
  const std::string earlier_summary = test::read_text(out / "summary.json");
  const pid_t pid = test::start_occsim({"run", kBelted, "--out", out.string(), "--no-plot"});
  REQUIRE(pid > 0);
  REQUIRE(test::wait_until([&] { return unfinished_frames(dir) >= 3; }, 120));
  ::kill(pid, SIGTERM);
  CHECK(exit_code(test::wait_for_exit(pid)) == 128 + SIGTERM);
  CHECK(partial_folders(dir).empty());
  CHECK(test::read_text(out / "summary.json") == earlier_summary);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    CHECK(whole_png(e.path()));
    ++frames;
  }
  CHECK(frames == 11);  // 10 ms at 1000 frames/s, both ends
}

TEST_CASE("SIGKILL leaves only a folder named unfinished, which the next run to it removes") {
  const fs::path dir = scratch("sigkill");
  const fs::path out = dir / "belted";
  const pid_t pid = test::start_occsim({"run", kBelted, "--out", out.string(), "--no-plot"});
  REQUIRE(pid > 0);
  REQUIRE(test::wait_until([&] { return unfinished_frames(dir) >= 3; }, 120));
  ::kill(pid, SIGKILL);
  test::wait_for_exit(pid);
  CHECK_FALSE(fs::exists(out));
  const std::vector<fs::path> left = partial_folders(dir);
  REQUIRE(left.size() == 1);
  // Killed while drawing frames: run.log, written after them, is not there (the channels and
  // summary.json, written before them for the plots drawn meanwhile, may be).
  CHECK_FALSE(fs::exists(left.front() / "run.log"));
  earlier_run(out);
  CHECK(partial_folders(dir).empty());
  CHECK(fs::exists(out / "summary.json"));
}

TEST_CASE("SIGTERM while occsim render redraws a run leaves the run's frames as they were") {
  const fs::path dir = scratch("render");
  const fs::path out = dir / "belted";
  // States every millisecond of the 0.2 s crash, drawn again at full size: about 4 s.
  REQUIRE(
      test::occsim_cli({"run", kBelted, "--out", out.string(), "--no-plot", "--no-render"}).code ==
      app::kExitOk);
  const pid_t pid = test::start_occsim({"render", out.string()});
  REQUIRE(pid > 0);
  REQUIRE(test::wait_until([&] { return unfinished_frames(out) >= 3; }, 120));
  ::kill(pid, SIGTERM);
  CHECK(exit_code(test::wait_for_exit(pid)) == 128 + SIGTERM);
  CHECK(partial_folders(out).empty());
  // The run was drawn without frames: there are still none, rather than a part of them.
  CHECK_FALSE(fs::exists(out / "frames"));
}

TEST_CASE("SIGTERM to a sweep stops its running cases, leaves nothing unfinished, and resumes") {
  const fs::path dir = scratch("sweep");
  // Two cases of 6 and 7 s simulated (over a second of computing each), run side by side.
  const std::vector<std::string> args = {"sweep",    kBelted,      "--param", "sim.duration_s=6,7",
                                         "--out",    dir.string(), "--jobs",  "2",
                                         "--no-plot"};
  const pid_t pid = test::start_occsim(args);
  REQUIRE(pid > 0);
  // Both cases are mid-simulation 1 s in.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ::kill(pid, SIGTERM);  // the sweep only, as a batch system's time limit would
  CHECK(exit_code(test::wait_for_exit(pid)) == 128 + SIGTERM);
  // The sweep waited for its cases: nothing of its process group is left running.
  CHECK((::kill(-pid, 0) == -1 && errno == ESRCH));
  CHECK(partial_folders(dir / "cases").empty());
  CHECK_FALSE(fs::exists(dir / "sweep.csv"));
  // The rerun runs the occsim program too: sweep cases are started as /proc/self/exe.
  std::string rerun = OCCSIM_BINARY;
  for (const std::string& a : args) rerun += " " + a;
  REQUIRE(std::system((rerun + " >/dev/null 2>&1").c_str()) == 0);
  const std::vector<std::string> rows = test::lines(test::read_text(dir / "sweep.csv"));
  REQUIRE(rows.size() == 3);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    CAPTURE(rows[i]);
    CHECK(rows[i].find(",ok,") != std::string::npos);
  }
}

}  // namespace
}  // namespace occsim
