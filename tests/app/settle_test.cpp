// Settling once: occsim settle, occupant.initial_state and the settle cache give the channels of
// a run that settled, byte for byte, and a speed sweep settles once (the occsim program, run as
// a user runs it).
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "scenes/scene_file.h"
#include "tests/app/cli_runner.h"
#include "tests/app/program_runner.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;

const std::string kFrontal = std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml";
const std::string kSled = std::string(OCCSIM_SOURCE_DIR) + "/scenes/sled_rigid_seat_belted.toml";
// 50 ms of crash: the belts and the knee bolster load, and the settled state is all that differs.
const std::string kShort = "sim.duration_s=0.05";

test::ProgramResult occsim(std::vector<std::string> args, const std::string& cache,
                           const fs::path& dir) {
  return test::run_occsim(std::move(args), {{}, {"OCCSIM_SETTLE_CACHE=" + cache}, "/dev/null"},
                          (dir / "stderr.txt").string());
}

// Runs the frontal crash for 50 ms into dir/name with the cache (or "off"); returns its run.log.
// channels.csv at float64: byte for byte is then bit for bit (and the precision, an output, is
// not part of the settled state's key).
std::string run(const fs::path& dir, const std::string& name, const std::string& cache,
                std::vector<std::string> sets = {}) {
  std::vector<std::string> args = {"run",         kFrontal,
                                   "--out",       (dir / name).string(),
                                   "--no-render", "--no-plot",
                                   "--set",       kShort,
                                   "--set",       "output.channels_csv_precision=float64"};
  for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
  const test::ProgramResult r = occsim(args, cache, dir);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  return test::read_text(dir / name / "run.log");
}

std::string channels(const fs::path& dir, const std::string& name) {
  return test::read_text(dir / name / "channels.csv");
}

TEST_CASE("a run from the settle cache has the channels of the run that settled, byte for byte") {
  const fs::path dir = test::scratch_dir("settle_cache");
  const std::string cache = (dir / "cache").string();
  const std::string settled = run(dir, "settled", cache);
  CHECK(settled.find("from the settle cache") == std::string::npos);
  const std::string cached = run(dir, "cached", cache);
  CHECK(cached.find("(from the settle cache, " + cache + "/") != std::string::npos);
  run(dir, "uncached", "off");
  CHECK(channels(dir, "cached") == channels(dir, "settled"));
  CHECK(channels(dir, "uncached") == channels(dir, "settled"));
  // The settling line (steps and energy) reads the same: only its source is added.
  const auto settle_line = [](const std::string& log) {
    const std::size_t at = log.find("settled: ");
    return log.substr(at, log.find(" at t = 0", at) - at);
  };
  CHECK(settle_line(cached) == settle_line(settled));
  // A different pulse settles the same way; a different seat gap does not.
  CHECK(run(dir, "slower", cache, {"pulse.speed_kmh=30"}).find("from the settle cache") !=
        std::string::npos);
  CHECK(run(dir, "lower", cache, {"occupant.seat_gap_m=0.01"}).find("from the settle cache") ==
        std::string::npos);
}

TEST_CASE("a run from the settle cache is assembled from the seated pose it keeps") {
  const fs::path dir = test::scratch_dir("settle_seated");
  const std::string cache = (dir / "cache").string();
  run(dir, "settled", cache);
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(cache)) entries.push_back(e.path());
  REQUIRE(entries.size() == 1);
  const std::string text = test::read_text(entries[0]);
  REQUIRE(text.find("[seated.joint_angles_rad]") != std::string::npos);
  // The knee's seated flexion is the passive joint's neutral (neutral = "initial"): nudged in
  // the cache entry, it changes the run, which proves the run took it from there.
  const std::size_t knee = text.find("\nr_knee = [", text.find("[seated.joint_angles_rad]"));
  REQUIRE(knee != std::string::npos);
  const std::size_t value = knee + std::string("\nr_knee = [").size();
  const std::size_t end = text.find(',', value);
  const double flexion = std::stod(text.substr(value, end - value));
  std::string nudged = text;
  nudged.replace(value, end - value, std::to_string(flexion + 0.05));
  test::write_text(entries[0], nudged);
  const std::string log = run(dir, "nudged", cache);
  CHECK(log.find("from the settle cache") != std::string::npos);
  CHECK(channels(dir, "nudged") != channels(dir, "settled"));
  // Put back, the cached run is the settled one byte for byte.
  test::write_text(entries[0], text);
  run(dir, "restored", cache);
  CHECK(channels(dir, "restored") == channels(dir, "settled"));
}

TEST_CASE("occsim settle writes the state that occupant.initial_state starts a run from") {
  const fs::path dir = test::scratch_dir("settle_command");
  const std::string state = (dir / "frontal.settled.toml").string();
  test::ProgramResult r =
      occsim({"settle", kFrontal, "--out", state, "--set", kShort}, "off", dir);
  REQUIRE(r.exit_code == 0);
  const std::string text = test::read_text(state);
  CHECK(text.find("format = \"occsim settled state 2\"") != std::string::npos);
  CHECK(text.find("[joints.r_knee]") != std::string::npos);
  CHECK(text.find("kind = \"contacts\"") != std::string::npos);
  run(dir, "settled", "off");
  const std::string log = run(dir, "from_state", "off", {"occupant.initial_state=" + state});
  CHECK(log.find("(from occupant.initial_state " + state + ")") != std::string::npos);
  CHECK(channels(dir, "from_state") == channels(dir, "settled"));
  // Settling is deterministic: a second settle writes the same file.
  r = occsim({"settle", kFrontal, "--out", (dir / "again.toml").string()}, "off", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(test::read_text(dir / "again.toml") == text);
}

TEST_CASE("every shipped scene that settles ends on its energy threshold, not on its time cap") {
  const fs::path dir = test::scratch_dir("settle_threshold");
  int settling = 0;
  for (const std::string& file : test::source_scene_files("scenes")) {
    const fs::path path = fs::path(OCCSIM_SOURCE_DIR) / file;
    const scenes::Scene scene = scenes::read_scene_file(path.string(), {});
    if (scene.settle.max_s <= 0) continue;
    ++settling;
    const std::string name = path.stem().string();
    CAPTURE(name);
    const std::string state = (dir / (name + ".toml")).string();
    REQUIRE(occsim({"settle", path.string(), "--out", state}, "off", dir).exit_code == 0);
    const std::string text = test::read_text(state);
    const auto value = [&](const std::string& key) {
      const std::size_t at = text.find("\n" + key + " = ");
      REQUIRE(at != std::string::npos);
      return std::stod(text.substr(at + key.size() + 4));
    };
    CHECK(value("kinetic_energy_J") < scene.settle.energy_J);
    CHECK(value("settle_steps") * scene.sim.time_step_s < scene.settle.max_s);
  }
  CHECK(settling >= 3);  // frontal_belted, frontal_unbelted, sled_rigid_seat_belted
}

TEST_CASE("a settled state of another scene is refused at occupant.initial_state") {
  const fs::path dir = test::scratch_dir("settle_misfit");
  const std::string state = (dir / "sled.settled.toml").string();
  REQUIRE(occsim({"settle", kSled, "--out", state}, "off", dir).exit_code == 0);
  const test::ProgramResult r =
      occsim({"run", kFrontal, "--out", (dir / "run").string(), "--no-render", "--no-plot",
              "--set", "occupant.initial_state=" + state},
             "off", dir);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("command line: --set occupant.initial_state: \"" + state +
                   "\" does not fit this scene: ") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "run"));
}

TEST_CASE("a speed sweep settles once and gives the sweep.csv of one that settles every case") {
  const fs::path dir = test::scratch_dir("settle_sweep");
  const std::string cache = (dir / "cache").string();
  for (const std::string& c : {cache, std::string("off")}) {
    const test::ProgramResult r =
        occsim({"sweep", kFrontal, "--param", "pulse.speed_kmh=20,40,56", "--jobs", "2", "--out",
                (dir / (c == "off" ? "each" : "once")).string(), "--no-plot"},
               c, dir);
    REQUIRE(r.exit_code == 0);
  }
  int settled = 0;
  for (const auto& e : fs::directory_iterator(dir / "once" / "cases"))
    if (fs::is_directory(e.path()))
      settled += test::read_text(e.path() / "run.log").find("from the settle cache") ==
                 std::string::npos;
  CHECK(settled == 1);
  CHECK(test::read_text(dir / "once" / "sweep.csv") == test::read_text(dir / "each" / "sweep.csv"));
}

}  // namespace
}  // namespace occsim
