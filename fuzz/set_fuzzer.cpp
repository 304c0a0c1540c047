// libFuzzer target: --set overrides (occsim run --set, and every sweep case) applied to a scene
// of defaults, one per input line: accepted or rejected with an InputError naming the override,
// never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "scenes/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> overrides;
  for (std::string line; std::getline(in, line);) overrides.push_back(line);
  try {
    occsim::scenes::parse_scene("", "fuzz.toml", overrides);
  } catch (const occsim::scenes::InputError&) {
  }
  return 0;
}
