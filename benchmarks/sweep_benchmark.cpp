// The costs around the simulation, each as a ratio measured in this run (issue 16's targets):
//   1. one run: `occsim run frontal_belted --no-render --no-plot` as a process against its
//      simulation's wall time (summary.json wall_time_s, settled from the cache; target 1.3);
//   2. a 100-case speed sweep (--jobs 2, --render none, --no-plot) against the ideal on 2 cores,
//      the cases' simulation times / 2 + one settling (target 1.2);
//   3. the 12-case sweep's speedup from --jobs 1 to --jobs 2, with the default channels.csv (no
//      target: one job already formats each case's channels.csv on the second core while it
//      simulates, two jobs format theirs after; and both settle first, alone).
//   4. the 12-case sweep's plots (occsim plot): drawn, and again with nothing changed (target:
//      under 1 s, made once per changed sweep).
// 1 and 2 with the default channels.csv (float32 digits), with channels.csv at float64
// (output.channels_csv_precision: exact, twice the text) and with output.channels_format = "npz"
// (NumPy's archive, copied instead of formatted: app/channels_npz.h). Each sweep starts from an
// empty settle cache (it settles once). Prints the figures; run from the build tree after
// building occsim.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml";

// Returns the wall time (s) of the occsim program run with `args` and the settle cache `cache`,
// started as the program alone (posix_spawn, no shell), its output thrown away.
double seconds(const std::vector<std::string>& args, const fs::path& cache) {
  ::setenv("OCCSIM_SETTLE_CACHE", cache.c_str(), 1);
  std::vector<char*> argv = {const_cast<char*>(OCCSIM_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  for (const int fd : {STDOUT_FILENO, STDERR_FILENO})
    posix_spawn_file_actions_addopen(&files, fd, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  int status = 0;
  if (posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ) != 0 ||
      waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    std::fprintf(stderr, "failed: occsim %s\n", args.front().c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  posix_spawn_file_actions_destroy(&files);
  return s;
}

double simulated_s(const fs::path& run) {
  std::ifstream in(run / "summary.json");
  return nlohmann::json::parse(in)["wall_time_s"].get<double>();
}

struct Sweep {
  double wall_s = 0;
  double simulated_s = 0;  // sum over the cases
  int cases = 0;
};

// Returns a sweep over speed of `values` with --jobs `jobs` and further --param options `more`.
Sweep sweep(const std::string& values, int jobs, const fs::path& dir,
            const std::vector<std::string>& more = {}) {
  fs::remove_all(dir);
  Sweep s;
  std::vector<std::string> args = {"sweep",
                                   kScene,
                                   "--param",
                                   "pulse.speed_kmh=" + values,
                                   "--render",
                                   "none",
                                   "--no-plot",
                                   "--jobs",
                                   std::to_string(jobs),
                                   "--out",
                                   (dir / "sweep").string()};
  args.insert(args.end(), more.begin(), more.end());
  s.wall_s = seconds(args, dir / "cache");
  for (const auto& e : fs::directory_iterator(dir / "sweep" / "cases")) {
    if (!fs::exists(e.path() / "summary.json")) continue;
    s.simulated_s += simulated_s(e.path());
    ++s.cases;
  }
  return s;
}

}  // namespace

int main() {
  const fs::path dir = fs::temp_directory_path() / "occsim_sweep_benchmark";
  fs::remove_all(dir);
  const std::pair<const char*, const char*> outputs[] = {
      {"channels.csv (float32, the default)", "output.channels_csv_precision=float32"},
      {"channels.csv at float64", "output.channels_csv_precision=float64"},
      {"channels.npz", "output.channels_format=npz"}};
  for (const auto& [output, set] : outputs) {
    std::printf("%s:\n", output);
    // 1. One run as a process, its settled state already cached (the first run settles).
    const std::vector<std::string> run = {
        "run", kScene, "--set", set, "--no-render", "--no-plot", "--out", (dir / "run").string()};
    const double settling_run_s = seconds(run, dir / "cache");
    const double settle_event_s = simulated_s(dir / "run");
    double best_process = 1e9, event_s = 0;
    for (int i = 0; i < 3; ++i) {
      const double p = seconds(run, dir / "cache");
      if (p < best_process) best_process = p, event_s = simulated_s(dir / "run");
    }
    std::printf(
        "  one run: process %.3f s, simulation %.3f s (from the settle cache): %.2f "
        "(target 1.3)\n",
        best_process, event_s, best_process / event_s);
    const double settle_s = settle_event_s - event_s;
    std::printf("  settling once: %.3f s (the first run: process %.3f s, simulation %.3f s)\n",
                settle_s, settling_run_s, settle_event_s);
    // 2. 100 cases on 2 cores against the ideal.
    const Sweep hundred = sweep("15.5:65:0.5", 2, dir / "hundred", {"--param", set});
    const double ideal = (hundred.simulated_s - settle_s) / 2 + settle_s;
    std::printf(
        "  %d-case sweep, --jobs 2: %.2f s; ideal (simulations / 2 + one settling) "
        "%.2f s: %.2f (target 1.2)\n",
        hundred.cases, hundred.wall_s, ideal, hundred.wall_s / ideal);
    fs::remove_all(dir / "cache");
  }
  // 3. The speedup of two jobs over one.
  const Sweep one = sweep("20:64:4", 1, dir / "one"), two = sweep("20:64:4", 2, dir / "two");
  std::printf("%d-case sweep: --jobs 1 %.2f s, --jobs 2 %.2f s, speedup %.2f\n", one.cases,
              one.wall_s, two.wall_s, one.wall_s / two.wall_s);
  // 4. That sweep's plots (matplotlib through /usr/bin/python3): drawn, then asked for again with
  // nothing changed, which draws nothing.
  const fs::path swept = dir / "two" / "sweep";
  const double drawn_s = seconds({"plot", swept.string()}, dir / "cache");
  const double again_s = seconds({"plot", swept.string()}, dir / "cache");
  std::printf(
      "%d-case sweep plots: drawn in %.2f s, %.3f s again with nothing changed (target: "
      "under 1 s, made once)\n",
      two.cases, drawn_s, again_s);
  fs::remove_all(dir);
}
