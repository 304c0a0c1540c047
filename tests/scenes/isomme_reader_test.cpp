// The ISO-MME reader: data sets as other tools write them (the tolerated irregularities of
// ../notes' list), and pinned messages for what it refuses.
#include "scenes/isomme_reader.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "scenes/input_error.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;
namespace isomme = scenes::isomme;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("occsim_test_isomme_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST_CASE("a data set written by another tool is read with its irregularities") {
  const fs::path dir = scratch("tolerant");
  // A BOM, LF ends, tabs and trailing spaces, a blank line, a cp1252 degree sign, a value with
  // colons, repeated Comments.
  write(dir / "T1.mme",
        "\xEF\xBB\xBF" "Data format edition number  :1.6\n"
        "Laboratory name\t\t:Lab \xB0 one   \n"
        "\n"
        "Timestamp                   :2024-05-01 10:32:45\n"
        "Comments                    :first\n"
        "Comments                    :second\n");
  // A lower-case channel folder and .chn.
  write(dir / "channel" / "t1.chn",
        "Instrumentation standard    :SAEJ211\r\n"
        "Number of channels          :3\r\n"
        "Name of channel 001         :11HEAD0000H3ACXA / head x\r\n"
        "Name of channel 002         :11TIRS0000000TI0 / time\r\n"
        "Name of channel 003         :11HEAD0000H3ACYA / head y\r\n");
  // No Reference channel at all: implicit times; a dropout.
  write(dir / "channel" / "T1.001",
        "Channel code                :11HEAD0000H3ACXA\n"
        "Sampling interval           :1.000000E-04\n"
        "Time of first sample        :-1.000000E-03\n"
        "Number of samples           :4\n"
        "1.5\n+2.5E+00\nNOVALUE\n-6.774550E-4\n\n");
  write(dir / "channel" / "T1.002",
        "Channel code                :11TIRS0000000TI0\n"
        "Name of the channel         :time\n"
        "Number of samples           :3\n"
        "0\n0.001\n0.003\n");
  // An explicit time channel, named by its code.
  write(dir / "channel" / "T1.003",
        "Channel code                :11HEAD0000H3ACYA\n"
        "Reference channel           :explicit\n"
        "Reference channel name      :11TIRS0000000TI0\n"
        "Number of samples           :3\n"
        "1\n2\n3\n");
  const isomme::DataSet set = isomme::read_data_set(dir.string());
  CHECK(set.test_number == "T1");
  CHECK(isomme::value_of(set.test, "Data format edition number") == "1.6");
  CHECK(isomme::value_of(set.test, "Laboratory name") == "Lab \xB0 one");
  CHECK(isomme::value_of(set.test, "Timestamp") == "2024-05-01 10:32:45");
  std::vector<std::string> comments;
  for (const isomme::Field& f : set.test)
    if (f.name == "Comments") comments.push_back(f.value);
  CHECK(comments == std::vector<std::string>{"first", "second"});
  REQUIRE(set.channels.size() == 3);
  const std::vector<double>& x = set.channels[0].samples;
  REQUIRE(x.size() == 4);
  CHECK(x[0] == 1.5);
  CHECK(x[1] == 2.5);
  CHECK(std::isnan(x[2]));
  CHECK(x[3] == -6.77455e-4);
  // t_i = t0 + i dt, the last one included (not linspace(t0, N dt, N)).
  const std::vector<double> t = isomme::channel_times_s(set, 0);
  CHECK(t == std::vector<double>{-1e-3, -1e-3 + 1 * 1e-4, -1e-3 + 2 * 1e-4, -1e-3 + 3 * 1e-4});
  CHECK(isomme::channel_times_s(set, 2) == std::vector<double>{0, 0.001, 0.003});
  // Folder or .mme: the same data set.
  CHECK(isomme::read_data_set((dir / "T1.mme").string()).channels.size() == 3);
}

TEST_CASE("channel codes decode into location, direction and filter class") {
  const std::optional<isomme::ChannelCode> c = isomme::decode_channel_code("13NECKUP00H3MOYB");
  REQUIRE(c);
  CHECK(c->test_object == '1');
  CHECK(c->position == '3');
  CHECK(c->main_location == "NECK");
  CHECK(c->fine_location_1 == "UP");
  CHECK(c->fine_location_3 == "H3");
  CHECK(c->dimension == "MO");
  CHECK(c->direction == 'Y');
  CHECK(isomme::cfc_of_filter_class(c->filter_class) == 600);
  CHECK(isomme::cfc_of_filter_class('0') == std::nullopt);
  CHECK_FALSE(isomme::decode_channel_code("13NECKUP00H3MOY"));
}

TEST_CASE("what the reader refuses, each with its file, line, key and allowed values") {
  struct Bad {
    std::string text, message;
  };
  const std::string head = "Channel code                :11HEAD0000H3ACXA\n";
  const Bad channels[] = {
      {head + "Number of samples           :3\n1\n2\n",
       "c.001:2: Number of samples: 3 but the file holds 2 samples (allowed: the number of "
       "sample lines)"},
      {head + "Number of samples           :1e30\n1\n",  // isomme_fuzzer: beyond any size_t
       "c.001:2: Number of samples: 1e30 but the file holds 1 samples (allowed: the number of "
       "sample lines)"},
      {head + "Number of samples           :two\n1\n",
       "c.001:2: Number of samples: \"two\" is not a count (allowed: a whole number >= 0)"},
      {head + "Sampling interval           :0\n1\n",
       "c.001:2: Sampling interval: \"0\" is not a positive number (allowed: > 0, s)"},
      {head + "Time of first sample        :soon\n1\n",
       "c.001:2: Time of first sample: \"soon\" is not a number (allowed: a finite number, s)"},
      {head + "1\n2,5\n",
       "c.001:3: sample: \"2,5\" is not a number (allowed: a number or NOVALUE)"},
  };
  for (const Bad& b : channels) {
    CAPTURE(b.message);
    CHECK_THROWS_WITH_AS(isomme::parse_channel(b.text, "c.001"), b.message.c_str(),
                         scenes::InputError);
  }
  CHECK_THROWS_WITH_AS(isomme::parse_fields("Title :a\nno colon here\n", "t.mme"),
                       "t.mme:2: line: \"no colon here\" has no colon (allowed: name :value lines)",
                       scenes::InputError);

  const fs::path dir = scratch("refused");
  fs::create_directories(dir);
  CHECK_THROWS_WITH_AS(isomme::read_data_set(dir.string()),
                       (dir.string() + ": data set: holds no .mme file (allowed: an ISO-MME "
                                       "data set's folder or .mme)")
                           .c_str(),
                       scenes::InputError);
  write(dir / "A.mme", "Title :a\n");
  CHECK_THROWS_WITH_AS(isomme::read_data_set(dir.string()),
                       ((dir / "A.mme").string() + ": Channel: no Channel folder beside it "
                                                   "(allowed: a data set with Channel/A.chn)")
                           .c_str(),
                       scenes::InputError);
  write(dir / "Channel" / "A.chn", "Number of channels :2\n");
  write(dir / "Channel" / "A.001", head + "1\n");
  CHECK_THROWS_WITH_AS(isomme::read_data_set(dir.string()),
                       ((dir / "Channel" / "A.chn").string() +
                        ": Number of channels: 2 but there is no A.002 (allowed: one data file "
                        "per channel)")
                           .c_str(),
                       scenes::InputError);
  write(dir / "B.mme", "Title :b\n");
  CHECK_THROWS_WITH_AS(isomme::read_data_set(dir.string()),
                       (dir.string() + ": data set: holds 2 .mme files (allowed: one data set "
                                       "per folder)")
                           .c_str(),
                       scenes::InputError);
}

}  // namespace
}  // namespace occsim
