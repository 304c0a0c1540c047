// libFuzzer target: a settled-state file (occsim settle, occupant.initial_state, the settle
// cache) is read or rejected with an InputError naming the line; an accepted one has unit
// quaternions and finite numbers for every link of the p50 body, and writes back to a text that
// reads as the same state.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz/p50_articulation.h"
#include "scenes/input_error.h"
#include "scenes/settled_state_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace occsim;
  const engine::Articulation& articulation = fuzz::p50_articulation();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const scenes::SettledStateFile f = scenes::parse_settled_state(text, "fuzz.toml", articulation);
    const engine::WorldSnapshot& w = f.state.world;
    if (w.q_joint_xyzw.size() != articulation.links.size() ||
        std::abs(w.q_base_W_xyzw.norm() - 1) > 1e-9 || !w.p_W_base_m.allFinite())
      std::abort();
    for (std::size_t k = 1; k < w.q_joint_xyzw.size(); ++k)
      if (std::abs(w.q_joint_xyzw[k].norm() - 1) > 1e-9 || !w.angles_rad[k].allFinite())
        std::abort();
    const std::string again = scenes::settled_state_toml(f, articulation);
    if (scenes::settled_state_toml(scenes::parse_settled_state(again, "again.toml", articulation),
                                   articulation) != again)
      std::abort();
  } catch (const scenes::InputError&) {
  }
  return 0;
}
