// libFuzzer target: an ISO-MME channel file (or .mme / .chn text) from another tool is read or
// rejected with an InputError naming the line; an accepted channel holds as many samples as its
// header says, and writing it and reading it back is stable: the second writing is the first.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/isomme_writer.h"
#include "scenes/input_error.h"
#include "scenes/isomme_reader.h"

namespace {

// Returns the channel's file as occsim writes it (the data set's third file).
std::string written(const occsim::scenes::isomme::Channel& c) {
  occsim::scenes::isomme::DataSet set;
  set.test_number = "F";
  set.channels = {c};
  return occsim::app::isomme_files(set).at(2).second;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace occsim::scenes;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    isomme::parse_fields(text, "fuzz.mme");
  } catch (const InputError&) {
  }
  try {
    const isomme::Channel c = isomme::parse_channel(text, "fuzz.001");
    if (const auto n = isomme::value_of(c.header, "Number of samples");
        n && *n != "NOVALUE" && std::stod(*n) != static_cast<double>(c.samples.size()))
      std::abort();
    const std::string once = written(c);
    const std::string twice = written(isomme::parse_channel(once, "once.001"));
    if (written(isomme::parse_channel(twice, "twice.001")) != twice) std::abort();
  } catch (const InputError&) {
  }
  return 0;
}
