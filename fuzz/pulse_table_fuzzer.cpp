// libFuzzer target: pulse tables are read or rejected with a message naming the line; an
// accepted table gives a finite pulse everywhere.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "engine/pulse.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    occsim::engine::PulseSpec spec = occsim::engine::read_pulse_table(text, "fuzz.csv");
    spec.speed_kmh = 40;
    const occsim::engine::Pulse pulse(spec);
    for (double t = 0; t < 0.3; t += 0.001)
      if (!std::isfinite(pulse.accel_g(t))) std::abort();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
