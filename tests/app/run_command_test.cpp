// occsim run: the run directory, --set, exit codes 2 and 3, and atomic replacement.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "app/exit_codes.h"
#include "tests/app/cli_runner.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;

const std::string kRoll = std::string(OCCSIM_SOURCE_DIR) + "/scenes/spacewalk_roll.toml";

std::string read(const fs::path& p) { return test::read_text(p); }

fs::path scratch(const std::string& name) { return test::scratch_dir("run_" + name); }

bool has_partial_folder(const fs::path& dir) { return !test::partial_folders(dir).empty(); }

TEST_CASE("occsim run writes channels, summary, the resolved scene and a log") {
  const fs::path dir = scratch("outputs");
  const fs::path out = dir / "roll";
  const test::Result r =
      test::occsim_cli({"run", kRoll, "--out", out.string(), "--set", "sim.duration_s=0.2"});
  REQUIRE(r.code == app::kExitOk);
  for (const char* f : {"channels.csv", "summary.json", "scene.resolved.toml", "run.log"})
    CHECK(fs::exists(out / f));
  CHECK(fs::exists(out / "states.csv"));
  CHECK(fs::exists(out / "frames" / "frame_00000.png"));
  CHECK_FALSE(has_partial_folder(dir));

  const std::vector<std::string> rows = test::lines(read(out / "channels.csv"));
  // 0.2 s at 500 Hz: samples at 0, 2 ms, ..., 200 ms.
  REQUIRE(rows.size() == 1 + 101);
  CHECK(rows[0].rfind("time_s,head_x_m,head_y_m,head_z_m,head_qw", 0) == 0);
  CHECK(rows[0].find("r_knee_flexion_deg") != std::string::npos);
  CHECK(rows[0].find("kinetic_energy_J") != std::string::npos);
  CHECK(rows.back().rfind("0.2,", 0) == 0);

  const nlohmann::json summary = nlohmann::json::parse(read(out / "summary.json"));
  CHECK(summary["complete"] == true);
  CHECK(summary["failure"].is_null());
  for (const char* key :
       {"yaw_deg", "pitch_deg", "roll_deg", "angular_momentum_drift_ratio", "torso_speed_mps"})
    CHECK(summary.contains(key));
  // A maneuver in free space has no injury criteria.
  CHECK_FALSE(summary.contains("hic15"));
  CHECK(read(out / "scene.resolved.toml").find("duration_s = 0.2") != std::string::npos);
}

TEST_CASE("a crash run's summary lists its criteria and run facts, not maneuver keys") {
  const fs::path out = scratch("crash_summary") / "frontal";
  REQUIRE(test::occsim_cli({"run", std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml",
                            "--out", out.string(), "--no-render", "--no-plot", "--set",
                            "sim.duration_s=0.03"})
              .code == app::kExitOk);
  const nlohmann::json summary = nlohmann::json::parse(read(out / "summary.json"));
  for (const char* key : {"sim_time_s", "steps", "settle_steps", "hic15", "chest_3ms_g", "nij",
                          "head_excursion_x_mm", "lap_belt_peak_kN"})
    CHECK(summary.contains(key));
  // A seated occupant's net reorientation and momentum drift say nothing about a crash.
  for (const char* key : {"yaw_deg", "pitch_deg", "roll_deg", "angular_momentum_drift_ratio",
                          "angular_momentum_max_Nms", "linear_momentum_max_Ns",
                          "com_displacement_max_m", "torso_speed_mps"})
    CHECK_FALSE(summary.contains(key));
}

TEST_CASE("--set overrides a key of an array of tables by index") {
  const fs::path out = scratch("set_index") / "roll";
  const test::Result r =
      test::occsim_cli({"run", kRoll, "--out", out.string(), "--set", "sim.duration_s=0.1", "--set",
                        "motion.phase.2.abduction_deg=30"});
  REQUIRE(r.code == app::kExitOk);
  CHECK(read(out / "scene.resolved.toml").find("abduction_deg = 30.0") != std::string::npos);
}

TEST_CASE("a bad override exits with 2, names it, and writes no run directory") {
  const fs::path dir = scratch("bad_input");
  const test::Result r = test::occsim_cli(
      {"run", kRoll, "--out", (dir / "roll").string(), "--set", "sim.duration_s=-1"});
  CHECK(r.code == app::kExitBadInput);
  CHECK(r.err ==
        "command line: --set sim.duration_s: -1 is outside the allowed range (allowed: 1e-06 to "
        "3600 s)\n");
  CHECK(fs::is_empty(dir));
}

TEST_CASE("a mesh assimp cannot read is bad input naming the scene's line and key, or the --set") {
  const fs::path dir = scratch("bad_mesh");
  std::ofstream(dir / "broken.glb", std::ios::binary) << "glTF but not really";
  const fs::path scene = dir / "scene.toml";
  std::ofstream(scene) << "[sim]\nduration_s = 0.01\n\n[[mesh]]\nfile = \"broken.glb\"\n";
  const fs::path out = dir / "run";
  const test::Result from_file = test::occsim_cli({"run", scene.string(), "--out", out.string()});
  CHECK(from_file.code == app::kExitBadInput);
  CHECK(from_file.err.rfind(scene.string() + ":5: mesh.0.file: \"broken.glb\" is not a mesh "
                                             "assimp reads: ",
                            0) == 0);
  CHECK(from_file.err.find("(allowed: OBJ, glTF, GLB, STL, PLY, ...)") != std::string::npos);
  const std::string broken = (dir / "broken.glb").string();
  const test::Result from_set = test::occsim_cli(
      {"run", scene.string(), "--out", out.string(), "--set", "mesh.0.file=" + broken});
  CHECK(from_set.code == app::kExitBadInput);
  CHECK(from_set.err.rfind("command line: --set mesh.0.file: \"" + broken + "\" is not a mesh",
                           0) == 0);
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(has_partial_folder(dir));
}

TEST_CASE("an unstable run exits with 3, names segment, quantity and time, and marks the summary") {
  const fs::path dir = scratch("unstable");
  const fs::path out = dir / "roll";
  // A runaway limit of 1 rad/s is crossed as soon as the arms swing.
  const test::Result r = test::occsim_cli(
      {"run", kRoll, "--out", out.string(), "--set", "sim.max_angular_speed_rad_s=1"});
  CHECK(r.code == app::kExitUnstable);
  CHECK(r.err.find("simulation unstable: ") != std::string::npos);
  CHECK(r.err.find("angular speed") != std::string::npos);
  CHECK(r.err.find("exceeds the runaway limit 1 rad/s at t = ") != std::string::npos);
  const nlohmann::json summary = nlohmann::json::parse(read(out / "summary.json"));
  CHECK(summary["complete"] == false);
  CHECK(summary["failure"].get<std::string>().find("at t = ") != std::string::npos);
  CHECK(test::lines(read(out / "channels.csv")).size() > 2);
  CHECK_FALSE(has_partial_folder(dir));
}

TEST_CASE("occsim render redraws a run's frames identical to those drawn during the run") {
  const fs::path out = scratch("render") / "roll";
  REQUIRE(test::occsim_cli({"run", kRoll, "--out", out.string(), "--set", "sim.duration_s=0.2",
                            "--set", "render.width=160", "--set", "render.height=90"})
              .code == app::kExitOk);
  // 0.2 s at 25 frames per simulated second, both ends included.
  std::vector<std::string> during;
  for (int i = 0; i < 6; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    REQUIRE(fs::exists(out / "frames" / name));
    during.push_back(read(out / "frames" / name));
  }
  CHECK_FALSE(fs::exists(out / "frames" / "frame_00006.png"));
  const test::Result r = test::occsim_cli({"render", out.string()});
  REQUIRE(r.code == app::kExitOk);
  for (int i = 0; i < 6; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    CHECK(read(out / "frames" / name) == during[i]);
  }
  // A rate that does not divide the recorded 25 frames/s is refused, frames untouched.
  const test::Result bad = test::occsim_cli({"render", out.string(), "--fps", "7"});
  CHECK(bad.code == app::kExitBadInput);
  CHECK(bad.err.find("command line: --fps: 7 frames/s does not divide the recorded 25") == 0);
}

TEST_CASE("--video writes animation.mp4 with ffmpeg, or says plainly that ffmpeg is missing") {
  const fs::path out = scratch("video") / "roll";
  const test::Result r =
      test::occsim_cli({"run", kRoll, "--out", out.string(), "--set", "sim.duration_s=0.1", "--set",
                        "render.width=160", "--set", "render.height=90", "--video"});
  REQUIRE(r.code == app::kExitOk);
  if (std::system("command -v ffmpeg > /dev/null 2>&1") == 0) {
    CHECK(fs::file_size(out / "animation.mp4") > 0);
  } else {
    CHECK_FALSE(fs::exists(out / "animation.mp4"));
    CHECK(r.err.find("no animation.mp4: the ffmpeg program is not installed") != std::string::npos);
  }
}

TEST_CASE("occsim export writes the run as a glTF binary with one animation track per segment") {
  const fs::path out = scratch("export") / "roll";
  REQUIRE(test::occsim_cli(
              {"run", kRoll, "--out", out.string(), "--no-render", "--set", "sim.duration_s=0.2"})
              .code == app::kExitOk);
  REQUIRE(test::occsim_cli({"export", out.string(), "--format", "glb"}).code == app::kExitOk);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile((out / "run.glb").string(), 0);
  REQUIRE(scene != nullptr);
  CHECK(scene->mNumMeshes == 15);
  REQUIRE(scene->mNumAnimations == 1);
  CHECK(scene->mAnimations[0]->mNumChannels == 15);
  // 0.2 s at 25 states per second, both ends.
  CHECK(scene->mAnimations[0]->mChannels[0]->mNumPositionKeys == 6);
  CHECK(test::occsim_cli({"export", out.string(), "--format", "fbx"}).code == app::kExitBadInput);
}

TEST_CASE("a rerun replaces the previous run directory as a whole") {
  const fs::path dir = scratch("rerun");
  const fs::path out = dir / "roll";
  REQUIRE(
      test::occsim_cli({"run", kRoll, "--out", out.string(), "--set", "sim.duration_s=0.1"}).code ==
      app::kExitOk);
  std::ofstream(out / "stale.txt") << "from an earlier run";
  REQUIRE(
      test::occsim_cli({"run", kRoll, "--out", out.string(), "--set", "sim.duration_s=0.1"}).code ==
      app::kExitOk);
  CHECK_FALSE(fs::exists(out / "stale.txt"));
  CHECK(fs::exists(out / "summary.json"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  CHECK(entries == 1);
}

}  // namespace
}  // namespace occsim
