// occsim validate (app/validate_command.h): the verdict against a published band, a source root
// without the validation cases refused, --case choosing cases, and the report holding every
// judged item. The cases
// themselves run in tests/scenes/nbdl_validation_test.cpp (NBDL) and tests/scenes/crash_test.cpp
// (Forman).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/exit_codes.h"
#include "app/validation.h"
#include "tests/app/cli_runner.h"

namespace occsim {
namespace {

TEST_CASE("a value is inside a published band within one SD, near within two") {
  const app::PublishedBand forman{"shoulder_belt_upper_peak_kN", 7.8, 0.6};
  CHECK(app::band_verdict(forman, 7.8) == "inside");
  CHECK(app::band_verdict(forman, 7.2) == "inside");  // the edge belongs to the band
  CHECK(app::band_verdict(forman, 8.9) == "near");
  CHECK(app::band_verdict(forman, 6.5) == "outside");
  CHECK(app::band_verdict(forman, std::nan("")) == "missing");
}

TEST_CASE("a point is inside a published region within both ranges, near within twice them") {
  // Kent 2004's diagonal belt: 0.7-2.4 kN at 19-58 mm; centre (38.5 mm, 1.55 kN), half widths
  // 19.5 mm and 0.85 kN.
  const app::PublishedRegion kent{"chest_deflection_mm", "belt_N", 19, 58, 700, 2400};
  CHECK(app::region_verdict(kent, 38.5, 1550) == "inside");
  CHECK(app::region_verdict(kent, 58, 2400) == "inside");     // the corner belongs to it
  CHECK(app::region_verdict(kent, 40, 3000) == "near");       // 1.7 half widths above the centre
  CHECK(app::region_verdict(kent, 78.5, 1550) == "outside");  // 2.05 half widths to the right
  CHECK(app::region_verdict(kent, 22, 13500) == "outside");
  CHECK(app::region_verdict(kent, std::nan(""), 1000) == "missing");
}

TEST_CASE("validate refuses a root without scenes/validation") {
  const test::Result r = test::occsim_cli({"validate", "--root", "/nonexistent"});
  CHECK(r.code == app::kExitBadInput);
  CHECK(r.err ==
        "command line: --root: \"/nonexistent\" has no scenes/validation (allowed: occsim's "
        "source tree, where the validation cases and their data are)\n");
}

TEST_CASE("validate --set overrides a key in every case") {
  // A subject no model has: the first case refuses it, naming the key; with the override
  // ignored the cases would run.
  const test::Result r =
      test::occsim_cli({"validate", "--root", OCCSIM_SOURCE_DIR, "--out",
                        "/tmp/occsim_test_validate_set", "--set", "occupant.subject=nobody"});
  CHECK(r.code == app::kExitBadInput);
  CHECK(r.err.find("occupant.subject: \"nobody\" is not a built-in subject") != std::string::npos);
}

TEST_CASE("validate --case runs only the cases it names or starts, and the trends between them") {
  const std::string out = "/tmp/occsim_test_validate_case";
  std::filesystem::remove_all(out);
  const test::Result r = test::occsim_cli(
      {"validate", "--root", OCCSIM_SOURCE_DIR, "--out", out, "--no-plot", "--case", "forman"});
  REQUIRE(r.code == app::kExitOk);
  std::istringstream csv(test::read_text(out + "/validate.csv"));
  std::string row;
  std::getline(csv, row);  // the header
  int bands = 0, trends = 0, onsets = 0;
  while (std::getline(csv, row)) {
    CAPTURE(row);
    const std::string case_name = row.substr(0, row.find(','));
    if (row.find(",band,") != std::string::npos) {
      CHECK(case_name.rfind("forman2009_", 0) == 0);
      ++bands;
    } else if (row.find(",trend,") != std::string::npos) {
      CHECK((case_name == "forman2009_standard_belt < forman2009_limited_belt" ||
             case_name == "forman2009_limited_belt < forman2009_standard_belt"));
      ++trends;
    } else {
      CHECK(row.rfind("passive joint moments,onset,", 0) == 0);
      ++onsets;
    }
  }
  // Two bands of each Forman case, their three trends, the joint moments as always.
  CHECK(bands == 4);
  CHECK(trends == 3);
  CHECK(onsets == 18);
  CHECK_FALSE(std::filesystem::exists(out + "/nbdl_1635"));
}

TEST_CASE("validate --case refuses a name that starts no case's") {
  const test::Result r = test::occsim_cli({"validate", "--root", OCCSIM_SOURCE_DIR, "--out",
                                           "/tmp/occsim_test_validate_nocase", "--case", "fornam"});
  CHECK(r.code == app::kExitBadInput);
  CHECK(r.err ==
        "command line: --case: \"fornam\" names no validation case (allowed: nbdl_1635, "
        "nbdl_1636, nbdl_1637, nbdl_1638, nbdl_1639, nbdl_1641, nbdl_1644, "
        "forman2009_standard_belt, forman2009_limited_belt, kent2004_diagonal_belt, "
        "haffner1996_pendulum, or the start of one)\n");
  CHECK_FALSE(std::filesystem::exists("/tmp/occsim_test_validate_nocase"));
}

TEST_CASE("validate's report shows every item of validate.csv, the joint moments included") {
  const std::string out = "/tmp/occsim_test_validate_report";
  std::filesystem::remove_all(out);
  const test::Result r =
      test::occsim_cli({"validate", "--root", OCCSIM_SOURCE_DIR, "--out", out, "--no-plot"});
  REQUIRE(r.code == app::kExitOk);
  const std::string report = test::read_text(out + "/report.md");
  std::istringstream csv(test::read_text(out + "/validate.csv"));
  std::string row;
  std::getline(csv, row);  // the header
  int rows = 0, moments = 0;
  while (std::getline(csv, row)) {
    // case,kind,item,... : the report's row starts "| case | kind | item |".
    const std::size_t a = row.find(','), b = row.find(',', a + 1), c = row.find(',', b + 1);
    const std::string md = "| " + row.substr(0, a) + " | " + row.substr(a + 1, b - a - 1) + " | " +
                           row.substr(b + 1, c - b - 1) + " |";
    CAPTURE(row);
    CHECK(report.find(md) != std::string::npos);
    ++rows;
    if (row.rfind("passive joint moments,onset,", 0) == 0) ++moments;
  }
  // 7 NBDL tests x 6 channels, 2 Forman cases x 2 bands, Kent's region, Haffner's 2 bands and
  // region, 3 trends, 8 fitted joint axes and the seated hip x 2 ends.
  CHECK(rows == 42 + 4 + 1 + 3 + 3 + 18);
  CHECK(moments == 18);
  CHECK(std::filesystem::exists(out + "/joint_moments/joint_moments.csv"));
  CHECK(std::filesystem::exists(out + "/bands/bands.csv"));
  CHECK(std::filesystem::exists(out + "/nbdl_1635/compare_curves.csv"));
  // --no-plot draws nothing: no plots and no kinematic sequences, none named in the report.
  CHECK_FALSE(std::filesystem::exists(out + "/nbdl_1635/sequence.png"));
  CHECK(report.find(".png") == std::string::npos);
}

TEST_CASE("validate's report names every plot it drew, drawn while later cases simulate") {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0) {
    MESSAGE("matplotlib is not installed: occsim makes no plots");
    return;
  }
  const std::string out = "/tmp/occsim_test_validate_plots";
  std::filesystem::remove_all(out);
  const test::Result r = test::occsim_cli({"validate", "--root", OCCSIM_SOURCE_DIR, "--out", out,
                                           "--case", "nbdl_1635", "--case", "kent"});
  REQUIRE(r.code == app::kExitOk);
  const std::string report = test::read_text(out + "/report.md");
  // NBDL's six rated channels, Kent's region, the bands and the joint moments: each plot drawn
  // and named, and every image the report names is there.
  for (const char* plot :
       {"nbdl_1635/plots/compare_head_x_accel_g.png",
        "nbdl_1635/plots/compare_head_y_rotation_deg.png",
        "kent2004_diagonal_belt/plots/region_belt_kent_on_body_N_vs_chest_deflection_mm.png",
        "bands/plots/bands.png", "joint_moments/plots/joint_moment_r_knee_flexion.png"}) {
    CAPTURE(plot);
    CHECK(std::filesystem::exists(out + "/" + plot));
    CHECK(report.find("](" + std::string(plot) + ")") != std::string::npos);
  }
  int named = 0;
  for (std::size_t at = report.find("]("); at != std::string::npos;
       at = report.find("](", at + 2)) {
    const std::string path = report.substr(at + 2, report.find(')', at) - at - 2);
    CAPTURE(path);
    CHECK(std::filesystem::exists(out + "/" + path));
    ++named;
  }
  // 2 sequences, 6 NBDL channels, Kent's region, the bands, 9 joint axes (8 fitted, the seated
  // hip).
  CHECK(named == 2 + 6 + 1 + 1 + 9);
  // No plotting scripts or logs are left behind.
  CHECK_FALSE(std::filesystem::exists(out + "/nbdl_1635/.occsim_plot.py"));
  CHECK_FALSE(std::filesystem::exists(out + "/nbdl_1635/.occsim_plot.log"));
}

}  // namespace
}  // namespace occsim
