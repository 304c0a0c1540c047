// occsim validate (app/validate_command.h): the verdict against a published band, and a source
// root without the validation cases refused. The cases themselves run in
// tests/scenes/nbdl_validation_test.cpp (NBDL) and tests/scenes/crash_test.cpp (Forman).
#include <doctest/doctest.h>

#include <cmath>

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

}  // namespace
}  // namespace occsim
