// libFuzzer target: the same bytes as a states.csv and as a states.npz (what occsim render and
// export read back) are read or rejected with an InputError; accepted poses are finite, with
// unit orientations and increasing times, one per link of the p50 body, with finite drawn points
// (the 9 of frontal_belted's belt, whose runs seed the corpus with both files).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/states_file.h"
#include "fuzz/p50_articulation.h"
#include "scenes/input_error.h"

constexpr std::size_t kDrawnPoints = 9;

namespace {

// Aborts unless the poses are as every accepted states file's must be.
void check(const std::vector<occsim::engine::PoseFrame>& poses,
           const occsim::engine::Articulation& articulation) {
  double last = -INFINITY;
  for (const occsim::engine::PoseFrame& f : poses) {
    if (!(f.time_s > last) || f.p_WScm_m.size() != articulation.links.size() ||
        f.q_WS.size() != articulation.links.size() || f.drawn_points_W.size() != kDrawnPoints)
      std::abort();
    for (const Eigen::Vector3d& p : f.drawn_points_W)
      if (!p.allFinite()) std::abort();
    last = f.time_s;
    for (std::size_t k = 0; k < f.q_WS.size(); ++k)
      if (!f.p_WScm_m[k].allFinite() || std::abs(f.q_WS[k].norm() - 1) > 1e-9) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace occsim;
  const engine::Articulation& articulation = fuzz::p50_articulation();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check(app::read_states_csv(text, "fuzz.csv", articulation, kDrawnPoints), articulation);
  } catch (const scenes::InputError&) {
  }
  try {
    check(app::read_states_npz(text, "fuzz.npz", articulation, kDrawnPoints), articulation);
  } catch (const scenes::InputError&) {
  }
  return 0;
}
