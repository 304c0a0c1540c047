// The occsim command: outputs, formats and exit codes, run in-process.
#include "app/cli.h"

#include <doctest/doctest.h>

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
