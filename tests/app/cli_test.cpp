// The occsim command: outputs, formats and exit codes, run in-process.
#include "app/cli.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/exit_codes.h"
#include "app/guide_report.h"
#include "tests/app/cli_runner.h"

using namespace occsim;

using test::lines;
using test::occsim_cli;
using test::Result;

namespace {

const std::string kFixtures = std::string(OCCSIM_SOURCE_DIR) + "/tests/bad_input/anthropometry/";

}  // namespace

TEST_CASE("Guide CSV has the documented header and one row per position and percentile") {
  const Result r = occsim_cli({"guide", "--format", "csv"});
  REQUIRE(r.code == app::kExitOk);
  CHECK(r.err.empty());
  const std::vector<std::string> rows = lines(r.out);
  REQUIRE(rows.size() == 1 + 31 * 5);
  CHECK(rows[0] == "position,percentile,x_in,z_in,ixx,iyy,izz,ixz,theta_deg,pixx,piyy,pizz");
  CHECK(rows[1].rfind("1,5,3.16", 0) == 0);
  CHECK(rows[5].rfind("1,95,", 0) == 0);
  CHECK(rows[155].rfind("31,95,", 0) == 0);
}

TEST_CASE("Guide text lists all 31 positions") {
  const Result r = occsim_cli({"guide"});
  REQUIRE(r.code == app::kExitOk);
  CHECK(r.out.find("POSITION 1: arms at attention; standing") != std::string::npos);
  CHECK(r.out.find("POSITION 31: Mercury configuration") != std::string::npos);
}

TEST_CASE("Body JSON carries every segment and joint and the whole-body mass") {
  const Result r = occsim_cli(
      {"body", "--subject", "p95", "--posture", "guide_31", "--format", "json", "--hanavan-units"});
  REQUIRE(r.code == app::kExitOk);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  CHECK(doc["segments"].size() == 15);
  CHECK(doc["joints"].size() == 14);
  double sum = 0;
  for (const auto& s : doc["segments"]) sum += s["mass_kg"].get<double>();
  // 200.8 lb in kg; the segment masses sum to it to rounding.
  CHECK(sum == doctest::Approx(200.8 * 0.45359237).epsilon(1e-12));
  CHECK(doc["whole_body"]["table_iv"]["theta_deg"].get<double>() ==
        doctest::Approx(31.23).epsilon(1e-3));
  CHECK(doc["segments"][0]["hanavan"]["SW_lb"].get<double>() ==
        doctest::Approx(0.079 * 200.8).epsilon(1e-12));
}

TEST_CASE("Body CSV has a row per segment and one for the whole body") {
  const Result r = occsim_cli({"body", "--format", "csv"});
  REQUIRE(r.code == app::kExitOk);
  const std::vector<std::string> rows = lines(r.out);
  REQUIRE(rows.size() == 1 + 15 + 1);
  CHECK(rows[1].rfind("head,ellipsoid,", 0) == 0);
  CHECK(rows[16].rfind("whole_body,,", 0) == 0);
}

TEST_CASE("Body reads an anthropometry file") {
  const Result r = occsim_cli(
      {"body", "--anthropometry", std::string(OCCSIM_SOURCE_DIR) + "/assets/subjects/p5.toml"});
  REQUIRE(r.code == app::kExitOk);
  CHECK(r.out.find("Subject p5, posture guide_1") == 0);
}

TEST_CASE("Bad input exits 2 with the message on stderr and nothing on stdout") {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"body", "--format", "xml"},
       "command line: --format: \"xml\" is not allowed (allowed: text, json, csv)\n"},
      {{"guide", "--format", "json"},
       "command line: --format: \"json\" is not allowed (allowed: text, csv)\n"},
      {{"body", "--subject", "p99"},
       "command line: --subject: \"p99\" is not a built-in subject (allowed: p5, p25, p50, p75, "
       "p95)\n"},
      {{"body", "--posture", "sitting"},
       "command line: --posture: \"sitting\" is not a named posture (allowed: guide_1 ... "
       "guide_31, naa_1 ... naa_7; `occsim postures` lists them)\n"},
      {{"body", "--anthropometry", kFixtures + "no_lower_leg.toml"},
       kFixtures + "no_lower_leg.toml:25: SPHYH: 18.5 in leaves no lower leg: its length is TIBH "
                   "- SPHYH (allowed (0, 18 in) below TIBH)\n"},
  };
  for (const Case& c : cases) {
    const Result r = occsim_cli(c.args);
    CAPTURE(c.args[0]);
    CHECK(r.code == app::kExitBadInput);
    CHECK(r.out.empty());
    CHECK(r.err == c.message);
  }
}

TEST_CASE("Command-line syntax errors exit 2 and help exits 0") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{},
        {"frobnicate"},
        {"body", "--unknown-flag"},
        {"body", "--subject", "p5", "--anthropometry", "x.toml"}}) {
    const Result r = occsim_cli(args);
    CHECK(r.code == app::kExitBadInput);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("occsim: command line: ", 0) == 0);
  }
  const Result help = occsim_cli({"--help"});
  CHECK(help.code == app::kExitOk);
  CHECK(help.out.find("guide") != std::string::npos);
}

TEST_CASE("Postures lists every named posture with its description") {
  const Result r = occsim_cli({"postures"});
  REQUIRE(r.code == app::kExitOk);
  const std::vector<std::string> rows = lines(r.out);
  REQUIRE(rows.size() == 31 + 7);
  CHECK(rows[0] == "guide_1\tarms at attention; standing");
  CHECK(rows[30] == "guide_31\tMercury configuration");
  CHECK(rows[37].rfind("naa_7\tMercury configuration", 0) == 0);
}

TEST_CASE("Hanavan units show each segment's weight in pounds") {
  const Result r = occsim_cli({"body", "--subject", "p50", "--hanavan-units"});
  REQUIRE(r.code == app::kExitOk);
  // Head weight .079 W = .079 * 161.9 lb = 12.790 lb (Eq. 2e).
  CHECK(r.out.find("head            12.790") != std::string::npos);
}

TEST_CASE(
    "every flag of run, render, export, sweep and plot rejects a bad value, writing nothing") {
  // One complete run to point render and export at (10 ms of the frontal crash, 1000 frames/s).
  const std::filesystem::path dir = test::scratch_dir("cli_flags");
  const std::string run = (dir / "run").string();
  const std::string scene = std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml";
  REQUIRE(occsim_cli({"run", scene, "--out", run, "--no-plot", "--set", "sim.duration_s=0.01",
                      "--set", "render.width=64", "--set", "render.height=36"})
              .code == app::kExitOk);
  const std::string missing = (dir / "missing").string();
  const std::string out = (dir / "out").string();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"run", missing + ".toml"},
       missing + ".toml: file: does not exist (allowed: a readable TOML file)\n"},
      {{"run", scene, "--set", "sim.duration_s"},
       "command line: --set sim.duration_s: is not an override (allowed: dotted.key=value, e.g. "
       "sim.duration_s=0.5)\n"},
      {{"run", scene, "--frobnicate"},
       "occsim: command line: The following argument was not expected: --frobnicate (see occsim "
       "--help)\n"},
      {{"render", missing},
       missing + "/scene.resolved.toml: file: is missing (allowed: a run directory written by "
                 "occsim run)\n"},
      {{"render", run, "--width", "5"},
       "occsim: command line: --width: Value 5 not in range 16 to 7680 (see occsim --help)\n"},
      {{"render", run, "--height", "99999"},
       "occsim: command line: --height: Value 99999 not in range 16 to 4320 (see occsim --help)\n"},
      {{"render", run, "--fps", "7"},
       "command line: --fps: 7 frames/s does not divide the recorded 1000 (allowed: 1000 / n for "
       "a whole number n)\n"},
      {{"render", run, "--camera", "fisheye"},
       "command line: --camera: \"fisheye\" is not allowed (allowed: side, front, top, iso, "
       "follow, follow_side, follow_top, custom)\n"},
      {{"export", run, "--format", "obj"},
       "command line: --format: \"obj\" is not allowed (allowed: glb, isomme)\n"},
      {{"sweep", scene, "--param", "pulse.speed_kmh=20"},
       "command line: --out: missing (allowed: a sweep folder)\n"},
      {{"sweep", scene, "--param", "speed", "--out", out},
       "command line: --param speed: is not a sweep parameter (allowed: key=start:stop:step or "
       "key=a,b,c)\n"},
      {{"sweep", scene, "--param", "pulse.speed_kmh=1:0:1", "--out", out},
       "command line: --param pulse.speed_kmh=1:0:1: is not a range (allowed: start:stop:step "
       "with numbers, step > 0, stop >= start)\n"},
      {{"sweep", scene, "--param", "pulse.speeed_kmh=20:40:10", "--out", out},
       "command line: --param pulse.speeed_kmh: unknown key (allowed: shape, speed_kmh, "
       "duration_s, crush_m, rise_s, fall_s, table, scale_table_to_speed, braking_g, start_s; did "
       "you mean speed_kmh?); no value of the sweep is accepted\n"},
      {{"sweep", scene, "--param", "pulse.speed_kmh=x,y", "--out", out},
       "command line: --param pulse.speed_kmh: \"x\" is not a number (allowed: 0 to 200 km/h); no "
       "value of the sweep is accepted\n"},
      // Refused before anything runs (a case would start this test program, not occsim).
      {{"sweep", scene, "--param", "pulse.speed_kmh=20:4e74:4", "--out", out},
       "command line: --param pulse.speed_kmh=20:4e74:4: makes more than 100000 values "
       "(allowed: up to 100000)\n"},
      {{"sweep", scene, "--param", "pulse.speed_kmh=0:999:1", "--param",
        "sim.sample_rate_hz=1:1000:1", "--param", "occupant.subject=p5,p50,p95", "--out", out},
       "command line: --param: the parameters make 3000000 cases (1000 x 1000 x 3 values; "
       "allowed: up to 100000 cases)\n"},
      {{"sweep", scene, "--param", "pulse.speed_kmh=20", "--jobs", "0", "--out", out},
       "occsim: command line: --jobs: Value 0 not in range 1 to 1024 (see occsim --help)\n"},
      {{"sweep", scene, "--param", "pulse.speed_kmh=20", "--render", "maybe", "--out", out},
       "command line: --render: \"maybe\" is not allowed (allowed: none, first, all)\n"},
      {{"sweep", scene, "--param", "pulse.speed_kmh=20", "--shard", "3/2", "--out", out},
       "command line: --shard: \"3/2\" is not a share (allowed: I/N with 1 <= I <= N)\n"},
      {{"sweep", "--merge", missing},
       missing + "/sweep.plan: scene: missing (allowed: a sweep.plan written by occsim sweep)\n"},
      {{"plot", missing},
       missing + ": dir: holds neither channels.csv (or .npz), sweep.csv nor compare.csv (allowed: "
                 "a run, "
                 "sweep or compare directory)\n"},
  };
  for (const Case& c : cases) {
    std::string command;
    for (const std::string& a : c.args) command += a + " ";
    CAPTURE(command);
    const Result r = occsim_cli(c.args);
    CHECK(r.code == app::kExitBadInput);
    CHECK(r.out.empty());
    CHECK(r.err == c.message);
    // Nothing new beside the one complete run.
    CHECK(std::distance(std::filesystem::directory_iterator(dir),
                        std::filesystem::directory_iterator()) == 1);
  }
  MESSAGE(cases.size() << " bad command lines rejected");
}
