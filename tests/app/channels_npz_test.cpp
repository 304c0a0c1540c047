// channels.npz (app/channels_npz.h): NumPy reads every channel exactly as occsim wrote it, occsim
// reads it back exactly, and a run written so compares and exports like its channels.csv twin.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "app/channels_npz.h"
#include "app/run_channels.h"
#include "app/states_file.h"
#include "io/output_file.h"
#include "scenes/input_error.h"
#include "scenes/scene_file.h"
#include "tests/app/cli_runner.h"
#include "tests/test_support.h"

namespace occsim {
namespace {

// Three channels over three samples, with the values a binary format must carry bit for bit.
Channels awkward() {
  Channels c;
  c.names = {"time_s", "head_x_accel_g", "chest_deflection_mm"};
  c.values = {0.0,  0.1,    -0.0,  // row 0
              1e-4, 1e-300, 5e-324, 2e-4, -1.7976931348623157e308, 123456789.125};
  return c;
}

// Returns what `command` prints on stdout.
std::string output_of(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  REQUIRE(p != nullptr);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
  pclose(p);
  return out;
}

TEST_CASE("NumPy reads every channel of a channels.npz exactly, in order") {
  // Debian's numpy (python3-numpy, installed by scripts/install_deps.sh) is the independent
  // reader: its zipfile checks each entry's CRC-32, its format module the .npy headers.
  const std::string path = "/tmp/occsim_test_channels.npz";
  io::write_file(path, app::channels_npz(awkward()));
  const std::string printed = output_of(
      "/usr/bin/python3 -c \"import numpy; z = numpy.load('" + path +
      "'); print(' '.join(z.files)); [print(' '.join(v.hex() for v in z[n].tolist())) for n in "
      "z.files]\"");
  std::istringstream in(printed);
  std::string names;
  std::getline(in, names);
  CHECK(names == "time_s head_x_accel_g chest_deflection_mm");
  const Channels c = awkward();
  for (std::size_t k = 0; k < c.names.size(); ++k)
    for (std::size_t r = 0; r < c.rows(); ++r) {
      std::string hex;
      in >> hex;
      CAPTURE(hex);
      const double v = std::strtod(hex.c_str(), nullptr);  // C99 hex floats are exact
      CHECK(std::memcmp(&v, &c.values[r * 3 + k], sizeof v) == 0);
    }
}

TEST_CASE("occsim reads its channels.npz back bit for bit") {
  Channels c = awkward();
  c.values[4] = std::numeric_limits<double>::quiet_NaN();
  const Channels back = app::read_channels_npz(app::channels_npz(c), "test.npz");
  CHECK(back.names == c.names);
  REQUIRE(back.values.size() == c.values.size());
  CHECK(std::memcmp(back.values.data(), c.values.data(), c.values.size() * sizeof(double)) == 0);
}

TEST_CASE("a channels.npz cut short or not occsim's is refused, naming what is wrong") {
  const std::string whole = app::channels_npz(awkward());
  const auto problem = [](const std::string& bytes) {
    try {
      app::read_channels_npz(bytes, "run/channels.npz");
    } catch (const scenes::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(problem(whole.substr(0, whole.size() - 30)).find("run/channels.npz: archive:") !=
        std::string::npos);
  CHECK(problem("time_s\n0\n").find("archive") != std::string::npos);
  std::string compressed = whole;
  compressed[8] = 8;  // the first entry's method: deflate, in its local header ...
  const std::size_t directory = whole.find(std::string("PK\x01\x02", 4));
  REQUIRE(directory != std::string::npos);
  compressed[directory + 10] = 8;  // ... and in the central directory
  CHECK(problem(compressed).find("time_s.npy: is not a stored .npy entry") != std::string::npos);
}

TEST_CASE("a run written as channels.npz compares, exports and draws like its channels.csv twin") {
  const std::string out = "/tmp/occsim_test_npz_run";
  // The twins: channels.csv at float64 (exact), channels.npz, and channels.csv at the default
  // float32.
  const std::pair<const char*, const char*> runs[] = {
      {"csv", "output.channels_csv_precision=float64"},
      {"npz", "output.channels_format=npz"},
      {"csv32", "output.channels_format=csv"}};
  for (const auto& [name, set] : runs) {
    std::filesystem::remove_all(out + "_" + name);
    const test::Result r = test::occsim_cli(
        {"run", std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml", "--no-render",
         "--no-plot", "--set", "sim.duration_s=0.01", "--set", set, "--out", out + "_" + name});
    REQUIRE(r.code == 0);
  }
  CHECK(std::filesystem::exists(out + "_npz/channels.npz"));
  CHECK(!std::filesystem::exists(out + "_npz/channels.csv"));
  const Channels csv = app::read_run_channels(out + "_csv");
  const Channels npz = app::read_run_channels(out + "_npz");
  CHECK(npz.names == csv.names);
  CHECK(npz.values == csv.values);  // channels.csv's float64 shortest round-trip digits are exact
  // At float32, time_s exact and every other value the same 32-bit float.
  const Channels csv32 = app::read_run_channels(out + "_csv32");
  REQUIRE(csv32.values.size() == npz.values.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < npz.values.size(); ++i)
    if (i % npz.names.size() == 0
            ? csv32.values[i] != npz.values[i]
            : static_cast<float>(csv32.values[i]) != static_cast<float>(npz.values[i]))
      ++differ;
  CHECK(differ == 0);
  // Python's zipfile checks every entry's CRC-32 (the run's entries span several pieces).
  CHECK(output_of("/usr/bin/python3 -c \"import zipfile; print(zipfile.ZipFile('" + out +
                  "_npz/channels.npz').testzip())\"") == "None\n");
  const test::Result exported =
      test::occsim_cli({"export", out + "_npz", "--format", "isomme", "--out", out + "_isomme"});
  CHECK(exported.code == 0);
  // Its states are states.npz, the same poses bit for bit, and occsim render draws the same
  // frames from them.
  CHECK(std::filesystem::exists(out + "_npz/states.npz"));
  CHECK(!std::filesystem::exists(out + "_npz/states.csv"));
  const engine::Articulation& a = test::p50_articulation();
  const std::size_t drawn =
      app::drawn_point_count(scenes::read_scene_file(out + "_npz/scene.resolved.toml", {}));
  const std::vector<engine::PoseFrame> csv_poses = app::read_run_states(out + "_csv", a, drawn);
  const std::vector<engine::PoseFrame> npz_poses = app::read_run_states(out + "_npz", a, drawn);
  REQUIRE(npz_poses.size() == csv_poses.size());
  for (std::size_t i = 0; i < npz_poses.size(); ++i) {
    CHECK(npz_poses[i].time_s == csv_poses[i].time_s);
    CHECK(npz_poses[i].p_WScm_m == csv_poses[i].p_WScm_m);
    CHECK(npz_poses[i].drawn_points_W == csv_poses[i].drawn_points_W);
    for (std::size_t k = 0; k < a.links.size(); ++k)
      CHECK(npz_poses[i].q_WS[k].coeffs() == csv_poses[i].q_WS[k].coeffs());
  }
  for (const char* format : {"csv", "npz"})
    REQUIRE(test::occsim_cli(
                {"render", out + "_" + format, "--fps", "200", "--width", "160", "--height", "90"})
                .code == 0);
  CHECK(test::read_text(out + "_npz/frames/frame_00001.png") ==
        test::read_text(out + "_csv/frames/frame_00001.png"));
}

}  // namespace
}  // namespace occsim
