// occsim sweep, run as a user runs it (the occsim program): identical tables whatever the
// scheduling, resumable after SIGKILL, failing cases recorded, trends with speed.
#include <doctest/doctest.h>
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "app/plot.h"
#include "tests/app/cli_runner.h"
#include "tests/app/program_runner.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;

const std::string kOccsim = OCCSIM_BINARY;
const std::string kScene = std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml";
const std::string kSpeeds = "pulse.speed_kmh=20:64:4";  // 12 cases

std::string read(const fs::path& p) { return test::read_text(p); }

fs::path scratch(const std::string& name) { return test::scratch_dir("sweep_" + name); }

int sh(const std::string& command) {
  return std::system((command + " 2>/dev/null >/dev/null").c_str());
}

std::string sweep(const std::string& name, const std::string& extra) {
  const fs::path dir = scratch(name);
  REQUIRE(sh(kOccsim + " sweep " + kScene + " --param " + kSpeeds + " --out " + dir.string() + " " +
             extra) == 0);
  return read(dir / "sweep.csv");
}

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) fields.push_back(f);
    out.push_back(fields);
  }
  return out;
}

std::vector<double> column(const std::string& csv, const std::string& name) {
  const auto r = rows(csv);
  std::size_t c = 0;
  while (r[0][c] != name) ++c;
  std::vector<double> v;
  for (std::size_t i = 1; i < r.size(); ++i) v.push_back(std::stod(r[i][c]));
  return v;
}

// Returns Spearman's rank correlation of v with its index (1: strictly increasing).
double rank_correlation_with_index(const std::vector<double>& v) {
  const std::size_t n = v.size();
  std::vector<double> rank(n);
  for (std::size_t i = 0; i < n; ++i) {
    double below = 0, equal = 0;
    for (std::size_t j = 0; j < n; ++j) {
      below += v[j] < v[i];
      equal += v[j] == v[i];
    }
    rank[i] = below + (equal + 1) / 2;  // ties share their mean rank
  }
  double d2 = 0;
  for (std::size_t i = 0; i < n; ++i)
    d2 += (rank[i] - static_cast<double>(i + 1)) * (rank[i] - static_cast<double>(i + 1));
  const double dn = static_cast<double>(n);
  return 1 - 6 * d2 / (dn * (dn * dn - 1));
}

TEST_CASE(
    "a 12-case speed sweep gives the same sweep.csv with 1 or 2 jobs, over MPI and in shards") {
  const std::string one = sweep("jobs1", "--jobs 1");
  CHECK(rows(one).size() == 13);
  CHECK(sweep("jobs2", "--jobs 2") == one);
  const fs::path shards = scratch("shards");
  for (const char* s : {"1/2", "2/2"})
    REQUIRE(sh(kOccsim + " sweep " + kScene + " --param " + kSpeeds + " --out " + shards.string() +
               " --shard " + s) == 0);
  REQUIRE(sh(kOccsim + " sweep --merge " + shards.string()) == 0);
  CHECK(read(shards / "sweep.csv") == one);
  if (sh("command -v mpirun") == 0) {
    const fs::path mpi_dir = scratch("mpi");
#ifdef OCCSIM_SANITIZED
    // OpenMPI unloads its components before the leak check: only the slow unwinder reaches the
    // suppressed OpenMPI libraries below them on the stack. (Not for every test: with llvmpipe's
    // JIT it deadlocks in libgcc's unwinder.)
    const std::string env = "ASAN_OPTIONS=$ASAN_OPTIONS:fast_unwind_on_malloc=0 ";
#else
    const std::string env;
#endif
    REQUIRE(sh(env + "mpirun --allow-run-as-root --oversubscribe -np 2 " + kOccsim + " sweep " +
               kScene + " --param " + kSpeeds + " --out " + mpi_dir.string()) == 0);
    CHECK(read(mpi_dir / "sweep.csv") == one);
  } else {
    MESSAGE("mpirun is not installed: no MPI comparison");
  }
}

TEST_CASE("a sweep's case writes, byte for byte, what occsim run writes for its values") {
  // The case runs in a copy of the sweep's process, on one of two jobs' cores (channels.csv
  // formatted after the run), the run on two (formatted as it runs): the same bytes.
  const fs::path dir = scratch("as_run");
  REQUIRE(sh(kOccsim + " sweep " + kScene + " --param pulse.speed_kmh=30,44 --jobs 2 --out " +
             (dir / "sweep").string()) == 0);
  REQUIRE(sh(kOccsim + " run " + kScene + " --set pulse.speed_kmh=44 --no-render --no-plot --out " +
             (dir / "run").string()) == 0);
  const fs::path case_dir = dir / "sweep" / "cases" / "pulse.speed_kmh=44";
  for (const char* file : {"channels.csv", "states.csv", "scene.resolved.toml"}) {
    CAPTURE(file);
    CHECK(read(case_dir / file) == read(dir / "run" / file));
  }
}

TEST_CASE("a sweep killed half way finishes when rerun, redoing only the unfinished cases") {
  const std::string uninterrupted = sweep("whole", "--jobs 2");
  const fs::path dir = scratch("killed");
  const pid_t pid = test::start_occsim(
      {"sweep", kScene, "--param", kSpeeds, "--out", dir.string(), "--jobs", "1"});
  REQUIRE(pid > 0);
  // Wait until a few cases are complete, then kill the sweep and its running case outright.
  const auto complete = [&] {
    std::vector<fs::path> found;
    if (fs::exists(dir / "cases"))
      for (const auto& e : fs::directory_iterator(dir / "cases"))
        if (!test::is_partial(e.path()) && fs::exists(e.path() / "summary.json"))
          found.push_back(e.path());
    return found;
  };
  test::wait_until([&] { return complete().size() >= 4; }, 60);
  ::kill(-pid, SIGKILL);
  test::wait_for_exit(pid);
  const std::size_t done_before = complete().size();
  CHECK(done_before >= 4);
  CHECK(done_before < 12);
  CHECK_FALSE(fs::exists(dir / "sweep.csv"));
  std::map<std::string, fs::file_time_type> stamps;
  for (const fs::path& p : complete())
    stamps[p.filename().string()] = fs::last_write_time(p / "summary.json");
  REQUIRE(sh(kOccsim + " sweep " + kScene + " --param " + kSpeeds + " --out " + dir.string()) == 0);
  CHECK(read(dir / "sweep.csv") == uninterrupted);
  // The killed case's unfinished folder is gone too.
  CHECK(test::partial_folders(dir / "cases").empty());
  // The cases complete before the kill were not run again.
  for (const auto& [name, stamp] : stamps)
    CHECK(fs::last_write_time(dir / "cases" / name / "summary.json") == stamp);
}

TEST_CASE("a case with an impossible parameter fails alone, with its reason in sweep.csv") {
  const fs::path dir = scratch("impossible");
  REQUIRE(sh(kOccsim + " sweep " + kScene + " --param pulse.speed_kmh=40,500 --out " +
             dir.string()) == 0);
  const auto r = rows(read(dir / "sweep.csv"));
  REQUIRE(r.size() == 3);
  CHECK(r[1][2] == "ok");
  CHECK(read(dir / "sweep.csv")
            .find("failed: command line: --set pulse.speed_kmh: 500 is outside "
                  "the allowed range (allowed: 0 to 200 km/h)") != std::string::npos);
}

TEST_CASE("a case that becomes unstable is a failed case, with its segment and time in sweep.csv") {
  const fs::path dir = scratch("unstable");
  // A runaway limit of 1 rad/s is crossed as soon as the crash swings the head; 500 is not.
  const std::string log = (dir / "stdout.txt").string();
  REQUIRE(std::system((kOccsim + " sweep " + kScene +
                       " --param sim.max_angular_speed_rad_s=1,500 --no-plot --out " +
                       (dir / "sweep").string() + " >" + log + " 2>/dev/null")
                          .c_str()) == 0);
  CHECK(read(log).find(": 2 cases, 1 failed") != std::string::npos);
  const std::vector<std::string> r = test::lines(read(dir / "sweep" / "sweep.csv"));
  REQUIRE(r.size() == 3);
  CHECK(r[1].find("failed: unstable: ") != std::string::npos);
  CHECK(r[1].find("exceeds the runaway limit 1 rad/s at t = ") != std::string::npos);
  CHECK(r[2].find(",ok,") != std::string::npos);
}

TEST_CASE("runs and sweeps are plotted through matplotlib when it is installed") {
  const fs::path dir = scratch("plots");
  const fs::path run = dir / "run";
  REQUIRE(sh(kOccsim + " run " + kScene + " --no-render --out " + run.string()) == 0);
  REQUIRE(sh(kOccsim + " sweep " + kScene + " --param pulse.speed_kmh=30,50 --out " +
             (dir / "sweep").string()) == 0);
  if (sh("/usr/bin/python3 -c 'import matplotlib'") != 0) {
    MESSAGE("matplotlib is not installed: occsim makes no plots");
    CHECK(sh(kOccsim + " plot " + run.string()) == 1);
    return;
  }
  for (const char* p :
       {"accelerations.png", "excursions.png", "belts.png", "neck.png", "pulse.png"})
    CHECK(fs::file_size(run / "plots" / p) > 10000);
  for (const char* p : {"hic15.png", "chest_3ms_g.png", "head_excursion_x_mm.png"})
    CHECK(fs::file_size(dir / "sweep" / "plots" / p) > 10000);
  // Only criteria are plotted, not the run's bookkeeping.
  CHECK_FALSE(fs::exists(dir / "sweep" / "plots" / "steps.png"));
  // Sweep cases plot nothing of their own; occsim plot redraws on request.
  CHECK_FALSE(fs::exists(dir / "sweep" / "cases" / "pulse.speed_kmh=30" / "plots"));
  fs::remove_all(run / "plots");
  CHECK(sh(kOccsim + " plot " + run.string()) == 0);
  CHECK(fs::exists(run / "plots" / "neck.png"));
}

TEST_CASE(
    "a run's plots are drawn while its frames are, and plots dropped unfinished leave nothing") {
  if (sh("/usr/bin/python3 -c 'import matplotlib'") != 0) {
    MESSAGE("matplotlib is not installed: occsim makes no plots");
    return;
  }
  const fs::path dir = scratch("plots_beside_frames");
  const fs::path run = dir / "run";
  REQUIRE(sh(kOccsim + " run " + kScene + " --set sim.duration_s=0.02 --out " + run.string()) == 0);
  CHECK(fs::file_size(run / "plots" / "accelerations.png") > 10000);
  CHECK(fs::exists(run / "plots" / ".made_from"));
  CHECK(fs::exists(run / "frames" / "frame_00020.png"));
  CHECK_FALSE(fs::exists(run / ".occsim_plot.py"));
  // Started and dropped (as when drawing the frames fails): the child is stopped, its script and
  // log removed, and no stamp says plots were made.
  fs::remove_all(run / "plots");
  { app::PlotsInProgress dropped("run", run.string()); }
  CHECK_FALSE(fs::exists(run / ".occsim_plot.py"));
  CHECK_FALSE(fs::exists(run / ".occsim_plot.log"));
  CHECK_FALSE(fs::exists(run / "plots" / ".made_from"));
  // Finished, they are made as make_plots makes them.
  std::ostringstream err;
  CHECK(app::PlotsInProgress("run", run.string()).finish(err) == app::PlotOutcome::made);
  CHECK(fs::exists(run / "plots" / ".made_from"));
}

TEST_CASE("Huston's lift and waitron are plotted: the ground's reaction and the arm's moments") {
  if (sh("/usr/bin/python3 -c 'import matplotlib'") != 0) {
    MESSAGE("matplotlib is not installed: occsim makes no plots");
    return;
  }
  const fs::path dir = scratch("huston_plots");
  for (const auto& [scene, plot] :
       {std::pair{"lifting_moon", "reaction.png"}, {"waiter_tray", "tray.png"}}) {
    const fs::path run = dir / scene;
    REQUIRE(sh(kOccsim + " run " + std::string(OCCSIM_SOURCE_DIR) + "/scenes/" + scene +
               ".toml --no-render --out " + run.string()) == 0);
    CHECK(fs::file_size(run / "plots" / plot) > 10000);
  }
}

TEST_CASE("sweep plots are drawn once per change of the sweep's table") {
  const fs::path dir = scratch("plots_once");
  const std::string sweep_command =
      kOccsim + " sweep " + kScene + " --out " + dir.string() + " --param pulse.speed_kmh=30,50";
  REQUIRE(sh(sweep_command) == 0);
  if (sh("/usr/bin/python3 -c 'import matplotlib'") != 0) {
    MESSAGE("matplotlib is not installed: occsim makes no plots");
    return;
  }
  const fs::path hic = dir / "plots" / "hic15.png";
  REQUIRE(fs::exists(hic));
  const auto drawn = fs::last_write_time(hic);
  // Rerun with nothing to do, and occsim plot: the same table, so the same plots.
  REQUIRE(sh(sweep_command) == 0);
  const fs::path said = dir / "plot.out";
  CHECK(std::system((kOccsim + " plot " + dir.string() + " > " + said.string()).c_str()) == 0);
  CHECK(read(said).find("up to date") != std::string::npos);
  CHECK(fs::last_write_time(hic) == drawn);
  // A plot removed by hand is drawn again.
  fs::remove(hic);
  CHECK(sh(kOccsim + " plot " + dir.string()) == 0);
  CHECK(fs::exists(hic));
  // A changed table (here one case fewer, as a sweep resumed or merged from shards may give)
  // redraws every plot.
  const auto redrawn = fs::last_write_time(hic);
  std::string table = read(dir / "sweep.csv");
  table.erase(table.rfind('\n', table.size() - 2) + 1);
  test::write_text(dir / "sweep.csv", table);
  CHECK(std::system((kOccsim + " plot " + dir.string() + " > " + said.string()).c_str()) == 0);
  CHECK(read(said).find("up to date") == std::string::npos);
  CHECK(fs::last_write_time(hic) != redrawn);
}

TEST_CASE("over 20-64 km/h the belted passenger's excursion, chest 3 ms and belt loads grow") {
  const std::string csv = sweep("trend", "--jobs 2");
  for (const char* k :
       {"head_excursion_x_mm", "chest_3ms_g", "lap_belt_peak_kN", "shoulder_belt_upper_peak_kN"}) {
    const std::string key(k);
    CAPTURE(key);
    const std::vector<double> v = column(csv, k);
    // Growing with speed: a rank correlation with speed of at least 0.85 (a load-limited belt
    // plateaus at its cap with filter ripple of 0.1 %, a lap belt dips at the lowest speeds
    // where the pretensioner dominates), and the 64 km/h value clearly above the 20 km/h one.
    CHECK(rank_correlation_with_index(v) > 0.85);
    CHECK(v.back() > 1.5 * v.front());
  }
  const std::vector<double> lower = column(csv, "shoulder_belt_lower_peak_kN");
  CHECK(rank_correlation_with_index(lower) > 0.85);
  CHECK(lower.back() > 2 * lower.front());
}

}  // namespace
}  // namespace occsim
