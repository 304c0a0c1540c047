// ISO-MME export of a crash run: the format's line rules, a byte-identical round trip through
// the reader, exact times, NaN through NOVALUE, channel codes that say what was measured, and
// J211's polarity where it is not occsim's (chest deflection).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/channels_csv.h"
#include "app/exit_codes.h"
#include "app/isomme_writer.h"
#include "scenes/input_error.h"
#include "scenes/isomme_reader.h"
#include "scenes/scene_file.h"
#include "tests/app/cli_runner.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;
namespace isomme = scenes::isomme;

// A 30 ms frontal_belted run with its data set (RUN/isomme), run once for these tests.
// channels.csv at float64: occsim export reads it back exactly, so the data set it writes is the
// run's own byte for byte (from float32 digits, %.6E would round a second time, and a value's
// seventh digit could differ by one).
const fs::path& exported_run() {
  static const fs::path run = test::frontal_belted_run(
      "isomme_run",
      {"sim.duration_s=0.03", "output.isomme=true", "output.channels_csv_precision=float64"});
  return run;
}

TEST_CASE("an exported data set keeps ISO-MME's line format") {
  const fs::path set = exported_run() / "isomme";
  std::size_t data_files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(set)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const bool data = name.size() > 4 && std::isdigit(static_cast<unsigned char>(name.back()));
    data_files += data;
    const std::string text = test::read_text(e.path());
    CAPTURE(name);
    REQUIRE(text.size() > 2);
    CHECK(text.substr(text.size() - 2) == "\r\n");
    std::size_t start = 0, lines = 0;
    bool header = true;
    while (start < text.size()) {
      const std::size_t end = text.find("\r\n", start);
      REQUIRE(end != std::string::npos);  // every line ends in CR LF, none in a bare LF
      const std::string line = text.substr(start, end - start);
      CHECK(line.find('\n') == std::string::npos);
      CHECK(line.size() <= 80);
      // Header lines: the colon in column 29; after a channel's header come its samples.
      if (line.find(':') == std::string::npos) header = false;
      if (header) CHECK(line.find(':') == 28);
      for (char c : line) CHECK(static_cast<unsigned char>(c) < 128);
      start = end + 2;
      ++lines;
    }
    CHECK(lines > 0);
  }
  const isomme::DataSet read = isomme::read_data_set(set.string());
  CHECK(std::to_string(data_files) ==
        isomme::value_of(isomme::parse_fields(
                             test::read_text(set / "Channel" / (read.test_number + ".chn")), "chn"),
                         "Number of channels"));
}

TEST_CASE("a data set read back and exported again is byte for byte the first") {
  const fs::path first = exported_run() / "isomme";
  const isomme::DataSet set = isomme::read_data_set(first.string());
  const fs::path second = test::scratch_dir("isomme_again");
  app::write_isomme(set, second);
  std::size_t files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(first)) {
    if (!e.is_regular_file()) continue;
    const fs::path relative = fs::relative(e.path(), first);
    CAPTURE(relative.string());
    CHECK(test::read_text(second / relative) == test::read_text(e.path()));
    ++files;
  }
  CHECK(files == set.channels.size() + 2);
}

TEST_CASE("exported channels keep the run's times exactly and its values to 7 digits") {
  const Channels run =
      app::read_channels_csv(test::read_text(exported_run() / "channels.csv"), "channels.csv");
  const isomme::DataSet set = isomme::read_data_set((exported_run() / "isomme").string());
  const std::vector<double> time = run.column_values("time_s");
  std::size_t checked = 0;
  for (std::size_t i = 0; i < set.channels.size(); ++i) {
    const isomme::Channel& c = set.channels[i];
    const std::string name = *isomme::value_of(c.header, "Name of the channel");
    const std::vector<double> values = run.column_values(name);
    if (values.empty()) continue;  // a criterion: one sample, from summary.json
    CAPTURE(name);
    REQUIRE(c.samples.size() == values.size());
    // t0 + i dt with dt = 1e-4 s exactly as printed, against the recorder's times: within a
    // rounding of the sum (1e-15 s), and the first and the count exact.
    const std::vector<double> t = isomme::channel_times_s(set, i);
    CHECK(t.front() == time.front());
    CHECK(t.size() == time.size());
    for (std::size_t k = 0; k < t.size(); ++k) CHECK(std::abs(t[k] - time[k]) < 1e-15);
    // %.6E keeps 7 significant digits at any magnitude: a relative error of at most 5e-7.
    for (std::size_t k = 0; k < values.size(); ++k)
      CHECK(std::abs(c.samples[k] - values[k]) <= 5e-7 * std::abs(values[k]));
    ++checked;
  }
  CHECK(checked >= 40);
}

TEST_CASE("a NaN sample is written NOVALUE and read back as NaN") {
  isomme::DataSet set;
  set.test_number = "NAN";
  set.test = {{"Comments", "b"}, {"Comments", "a"}};
  set.channels.push_back(
      {{{"Channel code", "11HEAD0000H3ACXA"}, {"Number of samples", "3"}}, {1.0, NAN, -2.0}});
  const fs::path dir = test::scratch_dir("isomme_nan");
  app::write_isomme(set, dir);
  CHECK(test::read_text(dir / "Channel" / "NAN.001").find("\r\nNOVALUE\r\n") != std::string::npos);
  const isomme::DataSet back = isomme::read_data_set(dir.string());
  REQUIRE(back.channels.size() == 1);
  CHECK(back.channels[0].samples[0] == 1.0);
  CHECK(std::isnan(back.channels[0].samples[1]));
  CHECK(back.channels[0].samples[2] == -2.0);
  CHECK(back.test[0].value == "b");
  CHECK(back.test[1].value == "a");
}

TEST_CASE("channel codes say where, which way and how filtered each channel is") {
  const isomme::DataSet set = isomme::read_data_set((exported_run() / "isomme").string());
  struct Expect {
    const char* name;
    const char* location;
    char direction;
    char filter_class;
  };
  // The filter classes of J211 as occsim applies them (post/crash_report.h).
  const Expect expected[] = {
      {"head_ax_g", "HEAD", 'X', 'A'},    {"head_az_unfiltered_g", "HEAD", 'Z', '0'},
      {"chest_ar_g", "CHST", 'R', 'C'},   {"pelvis_ay_g", "PELV", 'Y', 'A'},
      {"neck_fz_N", "NECK", 'Z', 'A'},    {"neck_my_Nm", "NECK", 'Y', 'B'},
      {"r_femur_fz_N", "FEMR", 'Z', 'B'}, {"belt_shoulder_upper_N", "SEBE", '0', 'D'},
      {"vehicle_ax_g", "VEHC", 'X', 'D'}, {"hic15", "HICR", 'R', 'X'},
      {"chest_3ms_g", "CHST", 'R', 'X'},
  };
  for (const Expect& e : expected) {
    CAPTURE(e.name);
    const isomme::Channel* found = nullptr;
    for (const isomme::Channel& c : set.channels)
      if (isomme::value_of(c.header, "Name of the channel") == e.name) found = &c;
    REQUIRE(found != nullptr);
    const auto code = isomme::decode_channel_code(*isomme::value_of(found->header, "Channel code"));
    REQUIRE(code);
    CHECK(code->test_object == '1');
    // frontal_belted's occupant sits front right; the vehicle's own channel has no seat.
    CHECK(code->position == (std::string(e.location) == "VEHC" ? '0' : '3'));
    CHECK(code->main_location == e.location);
    CHECK(code->direction == e.direction);
    CHECK(code->filter_class == e.filter_class);
    // A human body model carries no dummy code.
    if (std::string(e.location) != "SEBE") CHECK(code->fine_location_3 == "00");
  }
}

TEST_CASE("chest deflection is exported as J211's x displacement: compression negative") {
  const Channels run =
      app::read_channels_csv(test::read_text(exported_run() / "channels.csv"), "channels.csv");
  const isomme::DataSet set = isomme::read_data_set((exported_run() / "isomme").string());
  for (const char* name : {"chest_deflection_mm", "chest_deflection_unfiltered_mm"}) {
    CAPTURE(name);
    // Named as the negated occsim channel, so that occsim compare does not pair the two.
    const isomme::Channel* found = nullptr;
    for (const isomme::Channel& c : set.channels)
      if (isomme::value_of(c.header, "Name of the channel") == "-" + std::string(name)) found = &c;
    REQUIRE(found != nullptr);
    const auto code = isomme::decode_channel_code(*isomme::value_of(found->header, "Channel code"));
    REQUIRE(code);
    CHECK(code->main_location == "CHST");
    CHECK(code->dimension == "DS");
    CHECK(code->direction == 'X');
    CHECK(code->filter_class == (std::string(name) == "chest_deflection_mm" ? 'C' : '0'));
    CHECK(isomme::value_of(found->header, "Unit") == "mm");
    const std::vector<double> deflection = run.column_values(name);
    REQUIRE(found->samples.size() == deflection.size());
    // %.6E keeps 7 significant digits: a relative error of at most 5e-7.
    for (std::size_t k = 0; k < deflection.size(); ++k)
      CHECK(std::abs(found->samples[k] + deflection[k]) <= 5e-7 * std::abs(deflection[k]));
    // By 30 ms the pretensioned belt has pressed the sternum in by about 20 mm: the sign is
    // checked on a real compression.
    CHECK(*std::max_element(deflection.begin(), deflection.end()) > 10);
  }
}

TEST_CASE("occsim export --format isomme writes the data set the run wrote") {
  const fs::path out = test::scratch_dir("isomme_export") / "set";
  const test::Result r = test::occsim_cli(
      {"export", exported_run().string(), "--format", "isomme", "--out", out.string()});
  REQUIRE(r.code == app::kExitOk);
  // From the run's files, byte for byte what the run wrote from memory.
  std::size_t files = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(exported_run() / "isomme"))
    if (e.is_regular_file()) {
      const fs::path relative = fs::relative(e.path(), exported_run() / "isomme");
      CAPTURE(relative.string());
      CHECK(test::read_text(out / relative) == test::read_text(e.path()));
      ++files;
    }
  CHECK(files > 40);
}

TEST_CASE("a vehicle pulse is read from an ISO-MME channel file as measured") {
  // The exported unfiltered pulse of the run (10VEHC000000ACX0) drives the sled scene.
  const fs::path pulse = exported_run() / "isomme" / "Channel" / "frontal_belted.002";
  REQUIRE(test::read_text(pulse).find("10VEHC000000ACX0") != std::string::npos);
  const scenes::Scene sled = scenes::read_scene_file(
      std::string(OCCSIM_SOURCE_DIR) + "/scenes/sled_rigid_seat_belted.toml",
      {"pulse.table=" + pulse.string()});
  const Channels run =
      app::read_channels_csv(test::read_text(exported_run() / "channels.csv"), "channels.csv");
  const std::vector<double> a = run.column_values("vehicle_ax_unfiltered_g");
  const std::vector<double> t = run.column_values("time_s");
  REQUIRE(sled.pulse.spec.table_accel_g.size() == a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Times from t0 + i dt (a rounding of the sum), values to the file's 7 digits.
    CHECK(std::abs(sled.pulse.spec.table_time_s[i] - t[i]) < 1e-15);
    CHECK(std::abs(sled.pulse.spec.table_accel_g[i] - a[i]) <= 5e-7 * std::abs(a[i]));
  }
  // A channel that is no x acceleration is refused, naming the file and the code.
  fs::path neck;
  for (const auto& entry : fs::directory_iterator(exported_run() / "isomme" / "Channel"))
    if (test::read_text(entry.path()).substr(29, 16).find("NECKUP") == 2) neck = entry.path();
  REQUIRE(!neck.empty());
  const std::string neck_code = test::read_text(neck).substr(29, 16);
  const std::string sled_scene =
      std::string(OCCSIM_SOURCE_DIR) + "/scenes/sled_rigid_seat_belted.toml";
  CHECK_THROWS_WITH_AS(
      scenes::read_scene_file(sled_scene, {"pulse.table=" + neck.string()}),
      doctest::Contains("is no x acceleration (allowed: a code with AC X in characters 13-15"),
      scenes::InputError);
  CHECK(neck_code.substr(12, 2) != "AC");
}

TEST_CASE("a channels.csv that occsim did not write is refused with its line and column") {
  CHECK_THROWS_WITH_AS(app::read_channels_csv("time_s,a_m\n0,1\n0.1,x\n", "c.csv"),
                       "c.csv:3: a_m: \"x\" is not a number (allowed: numbers as occsim run "
                       "writes)",
                       scenes::InputError);
  CHECK_THROWS_WITH_AS(app::read_channels_csv("time_s,a_m\n0,1,2\n", "c.csv"),
                       "c.csv:2: row: more values than the 2 channels (allowed: one per channel)",
                       scenes::InputError);
  CHECK_THROWS_WITH_AS(app::read_channels_csv("time_s,a_m\n0\n", "c.csv"),
                       "c.csv:2: row: 1 values for 2 channels (allowed: one per channel)",
                       scenes::InputError);
}

}  // namespace
}  // namespace occsim
