// libFuzzer target: the scene parser must accept or reject any text with an InputError, never
// crash, hang or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenes/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    occsim::scenes::parse_scene(text, "fuzz.toml", {});
  } catch (const occsim::scenes::InputError&) {
  }
  return 0;
}
