// libFuzzer target: a channels.csv (what occsim export reads back) is read or rejected with an
// InputError naming the line and the channel; accepted channels are rectangular, and writing
// them and reading them back gives the same numbers (shortest round-trip digits).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/channels_csv.h"
#include "scenes/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace occsim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Channels c = app::read_channels_csv(text, "fuzz.csv");
    if (c.names.empty() || c.values.size() != c.rows() * c.names.size()) std::abort();
    const Channels back =
        app::read_channels_csv(app::channels_csv(c, app::CsvPrecision::float64), "back.csv");
    if (back.names != c.names || back.values.size() != c.values.size()) std::abort();
    for (std::size_t i = 0; i < c.values.size(); ++i)
      if (!(back.values[i] == c.values[i] ||
            (std::isnan(back.values[i]) && std::isnan(c.values[i]))))
        std::abort();
  } catch (const scenes::InputError&) {
  }
  return 0;
}
