// occsim compare: a run against its own ISO-MME export (through the importer), against that
// export made into another tool's (paired by channel codes, units and signs) and against a CSV
// from elsewhere (comments, CR LF, another sample rate), compare.csv's columns, the overlay
// plots, and the messages for references and channels that do not fit.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "app/channels_csv.h"
#include "app/exit_codes.h"
#include "app/isomme_writer.h"
#include "engine/pulse.h"
#include "scenes/isomme_reader.h"
#include "tests/app/cli_runner.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;

// A 30 ms frontal_belted run with its ISO-MME data set, once for these tests.
const fs::path& rated_run() {
  static const fs::path run =
      test::frontal_belted_run("compare_run", {"sim.duration_s=0.03", "output.isomme=true"});
  return run;
}

// Returns compare.csv's rows as name -> rating.
std::map<std::string, double> ratings(const fs::path& dir) {
  std::map<std::string, double> r;
  const std::vector<std::string> rows = test::lines(test::read_text(dir / "compare.csv"));
  REQUIRE(!rows.empty());
  CHECK(rows.front() ==
        "channel,reference,start_s,end_s,samples,shift_ms,corridor,phase,magnitude,slope,rating,"
        "grade,inner_corridor,outer_corridor");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::vector<std::string> cells;
    std::size_t from = 0;
    for (std::size_t comma; (comma = rows[i].find(',', from)) != std::string::npos;
         from = comma + 1)
      cells.push_back(rows[i].substr(from, comma - from));
    cells.push_back(rows[i].substr(from));
    REQUIRE(cells.size() == 14);
    r[cells[0]] = std::stod(cells[10]);
  }
  return r;
}

TEST_CASE("a run rated against its own ISO-MME export is excellent on every channel") {
  const fs::path out = test::process_scratch_dir("compare_isomme");
  const test::Result r =
      test::occsim_cli({"compare", rated_run().string(), (rated_run() / "isomme").string(), "--out",
                        out.string(), "--no-plot"});
  REQUIRE(r.code == app::kExitOk);
  const auto rated = ratings(out);
  CHECK(rated.size() > 30);  // every crash channel the export carries under its occsim name
  // The export keeps 7 significant digits: nothing visible to the rating's 3 decimals.
  for (const auto& entry : rated) {
    const std::string& name = entry.first;  // a named variable: CAPTURE cannot take a binding
    CAPTURE(name);
    CHECK(entry.second > 0.999);
  }
}

TEST_CASE("another tool's data set is paired by its channel codes, in occsim's units and signs") {
  // The run's own export made into another tool's: no occsim names, the occupant in the front
  // left seat, a Hybrid III's dummy code, and the head's x acceleration in m/s^2.
  namespace isomme = scenes::isomme;
  isomme::DataSet set = isomme::read_data_set((rated_run() / "isomme").string());
  for (isomme::Channel& c : set.channels) {
    std::string& code = c.header.front().value;  // the Channel code comes first
    REQUIRE(c.header.front().name == "Channel code");
    const std::string location = code.substr(2, 4);
    if (location != "SEBE" && location != "VEHC")
      code = code.substr(0, 1) + "1" + code.substr(2, 8) + "H3" + code.substr(12);
    for (isomme::Field& f : c.header)
      if (f.name == "Name of the channel") f.value = "NOVALUE";
    if (code == "11HEAD0000H3ACXA") {
      for (double& y : c.samples) y *= engine::kStandardGravity;
      for (isomme::Field& f : c.header)
        if (f.name == "Unit") f.value = "m/s**2";
    }
  }
  const fs::path other = test::process_scratch_dir("compare_other_tool");
  app::write_isomme(set, other);
  const fs::path out = test::process_scratch_dir("compare_by_code");
  const test::Result r = test::occsim_cli(
      {"compare", rated_run().string(), other.string(), "--out", out.string(), "--no-plot"});
  REQUIRE(r.code == app::kExitOk);
  const auto rated = ratings(out);
  CHECK(rated.size() > 30);  // every coded channel but the two belt spans without a site
  CHECK(rated.count("head_ax_g") == 1);
  CHECK(rated.count("chest_deflection_mm") == 1);
  CHECK(rated.count("belt_shoulder_chest_N") == 0);  // its code is also belt_lap_front_N's
  for (const auto& entry : rated) {
    const std::string& name = entry.first;
    CAPTURE(name);
    CHECK(entry.second > 0.999);  // 7 digits kept, through m/s^2 and back for the head's x
  }
}

TEST_CASE("a reference in J211's polarity is rated negated with NAME=-REF_NAME") {
  // The export writes the chest deflection as J211's x displacement (compression negative) under
  // its code, 13CHST000000DSXC (frontal_belted's occupant sits front right): negated, it is the
  // run's own channel; as it is, it is not (its sign is the opposite while the belt presses the
  // chest 20 mm).
  const std::string code = "13CHST000000DSXC";
  const auto rating_of = [&](const std::string& reference, const char* folder) {
    const fs::path out = test::process_scratch_dir(folder);
    const test::Result r = test::occsim_cli(
        {"compare", rated_run().string(), (rated_run() / "isomme").string(), "--channel",
         "chest_deflection_mm=" + reference, "--out", out.string(), "--no-plot"});
    REQUIRE(r.code == app::kExitOk);
    const auto rated = ratings(out);
    REQUIRE(rated.count("chest_deflection_mm") == 1);
    return rated.at("chest_deflection_mm");
  };
  CHECK(rating_of("-" + code, "compare_negated") > 0.999);  // 7 digits kept, as above
  CHECK(rating_of(code, "compare_as_is") < 0.5);
}

TEST_CASE("a reference CSV from elsewhere, at a fifth of the rate, rates near 1") {
  const Channels run =
      app::read_channels_csv(test::read_text(rated_run() / "channels.csv"), "channels.csv");
  const std::vector<double> t = run.column_values("time_s");
  const std::vector<double> ax = run.column_values("head_ax_g");
  std::string csv = "# head x acceleration, every fifth sample\r\ntime_s,test_1\r\n\r\n";
  for (std::size_t i = 0; i < t.size(); i += 5) {
    char row[64];
    std::snprintf(row, sizeof row, "%.17g,%.17g\r\n", t[i], ax[i]);
    csv += row;
  }
  const fs::path dir = test::process_scratch_dir("compare_csv");
  test::write_text(dir / "reference.csv", csv);
  const test::Result r =
      test::occsim_cli({"compare", rated_run().string(), (dir / "reference.csv").string(),
                        "--channel", "head_ax_g=test_1", "--out", (dir / "out").string()});
  CAPTURE(r.err);
  REQUIRE((r.code == app::kExitOk || r.code == app::kExitNoPlots));
  // Interpolating every fifth sample of a CFC 1000 signal back to every sample: the corridor
  // and magnitude stay near 1; the slope error of the straight segments is what costs most.
  CHECK(ratings(dir / "out").at("head_ax_g") > 0.9);
  CHECK(r.out.find("head_ax_g") != std::string::npos);
  if (r.code == app::kExitOk) CHECK(fs::exists(dir / "out" / "plots" / "compare_head_ax_g.png"));
}

TEST_CASE("a table's CR ends, blank lines and # lines are skipped, and it writes back the same") {
  // The last input is the channels_csv fuzzer's find: a name that ended in a CR of its own.
  for (const std::string& text : {std::string("# from a logger\r\ntime_s,a\r\n\r\n0,1\r\n1,2\r\n"),
                                  std::string("1,.1,.\r\r")}) {
    const Channels c = app::read_channels_csv(text, "t.csv");
    for (const std::string& name : c.names) CHECK(name.find('\r') == std::string::npos);
    const Channels back =
        app::read_channels_csv(app::channels_csv(c, app::CsvPrecision::float64), "back.csv");
    CHECK(back.names == c.names);
    CHECK(back.values == c.values);
  }
}

TEST_CASE("compare names the channel or reference that does not fit") {
  const fs::path dir = test::process_scratch_dir("compare_bad");
  test::write_text(dir / "late.csv", "time_s,x\n5.0,1\n5.1,2\n");
  test::write_text(dir / "no_time.csv", "t,x\n0,1\n");
  const std::string run = rated_run().string();
  const std::string late = (dir / "late.csv").string(), no_time = (dir / "no_time.csv").string();
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"compare", run, (dir / "missing.csv").string()},
       (dir / "missing.csv").string() +
           ": reference: is missing (allowed: a CSV with time_s, or an ISO-MME data set)\n"},
      {{"compare", run, no_time},
       no_time + ":1: header: \"t\" comes first (allowed: time_s first)\n"},
      {{"compare", run, late},
       "command line: --channel: missing: the run and " + late +
           " have no channel name or code in common (allowed: NAME=REF_NAME, e.g. "
           "head_x_accel_g=test_1635)\n"},
      {{"compare", run, late, "--channel", "head_ax_g=x"},
       late + ": x: overlaps the run's head_ax_g in 0 samples (allowed: 3 or more, the same "
              "time axis)\n"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args.back());
    const test::Result r = test::occsim_cli(c.args);
    CHECK(r.code == app::kExitBadInput);
    CHECK(r.err == c.message);
  }
}

}  // namespace
}  // namespace occsim
