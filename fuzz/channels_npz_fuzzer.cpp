// libFuzzer target: a channels.npz (what occsim compare and export read back from a run written
// with output.channels_format = "npz") is read or rejected with an InputError naming the entry;
// accepted channels are rectangular, and writing them and reading them back gives the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "app/channels_npz.h"
#include "scenes/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace occsim;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const Channels c = app::read_channels_npz(bytes, "fuzz.npz");
    if (c.names.empty() || c.values.size() != c.rows() * c.names.size()) std::abort();
    const Channels back = app::read_channels_npz(app::channels_npz(c), "back.npz");
    if (back.names != c.names || back.values.size() != c.values.size() ||
        std::memcmp(back.values.data(), c.values.data(), c.values.size() * sizeof(double)) != 0)
      std::abort();
  } catch (const scenes::InputError&) {
  }
  return 0;
}
