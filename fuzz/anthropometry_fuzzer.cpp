// libFuzzer target: anthropometry files are accepted or rejected with an InputError, never more.
#include <cstddef>
#include <cstdint>
#include <string>

#include "body/hanavan_design.h"
#include "scenes/anthropometry_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // An accepted file must also design a valid body.
    occsim::body::design_body(occsim::scenes::parse_anthropometry(text, "fuzz.toml").anthropometry);
  } catch (const occsim::scenes::InputError&) {
  }
  return 0;
}
