// libFuzzer target: a states.csv (what occsim render and export read back) is read or rejected
// with an InputError naming the line; accepted poses are finite, with unit orientations and
// increasing times, one per link of the p50 body, with finite drawn points (the 9 of
// frontal_belted's belt, whose run seeds the corpus).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/states_file.h"
#include "fuzz/p50_articulation.h"
#include "scenes/input_error.h"

constexpr std::size_t kDrawnPoints = 9;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace occsim;
  const engine::Articulation& articulation = fuzz::p50_articulation();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<engine::PoseFrame> poses =
        app::read_states_csv(text, "fuzz.csv", articulation, kDrawnPoints);
    double last = -INFINITY;
    for (const engine::PoseFrame& f : poses) {
      if (!(f.time_s > last) || f.p_WScm_m.size() != articulation.links.size() ||
          f.q_WS.size() != articulation.links.size() || f.drawn_points_W.size() != kDrawnPoints)
        std::abort();
      for (const Eigen::Vector3d& p : f.drawn_points_W)
        if (!p.allFinite()) std::abort();
      last = f.time_s;
      for (std::size_t k = 0; k < f.q_WS.size(); ++k)
        if (!f.p_WScm_m[k].allFinite() || std::abs(f.q_WS[k].norm() - 1) > 1e-9) std::abort();
    }
  } catch (const scenes::InputError&) {
  }
  return 0;
}
