#include "app/output_memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/recorder.h"
#include "scenes/toml_reader.h"

namespace occsim::app {

OutputEstimate estimate_outputs(const scenes::Assembly& a, bool crash) {
  const engine::SimulationSettings& s = a.settings;
  const engine::Recorder recorder(a.articulation, s.channels, a.elements, s.frame_accel_W_mps2,
                                  s.sensors);
  const double steps = std::round(s.duration_s / a.world->time_step_s());
  OutputEstimate e;
  e.samples = std::floor(steps / s.steps_per_sample) + 1;
  e.channels = static_cast<double>(recorder.channels().names.size());
  e.poses = s.steps_per_pose > 0 ? std::floor(steps / s.steps_per_pose) + 1 : 0;
  const double links = static_cast<double>(a.articulation.links.size());
  std::vector<Eigen::Vector3d> points_W;
  for (const auto& element : a.elements) element->drawn_points_W(a.world->state(), points_W);
  const double drawn = static_cast<double>(points_W.size());
  const double bytes_per_value = 8 + (crash ? 8 : 0) + kCsvBytesPerValue + kWorkingBytesPerValue;
  e.bytes = e.samples * e.channels * bytes_per_value +
            e.poses * (links * 7 + drawn * 3) * (8 + kCsvBytesPerValue);
  return e;
}

double memory_limit_bytes() {
  double limit = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) *
                 static_cast<double>(::sysconf(_SC_PAGESIZE));
  for (int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit r {};
    if (::getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY)
      limit = std::min(limit, static_cast<double>(r.rlim_cur));
  }
  return limit;
}

std::string bytes_text(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (bytes >= 1024 && u < 5) {
    bytes /= 1024;
    ++u;
  }
  char text[32];
  std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return text;
}

void check_outputs_fit(const scenes::Scene& scene, const OutputEstimate& e, double limit_bytes) {
  if (e.bytes <= limit_bytes) return;
  char counts[160];
  std::snprintf(counts, sizeof counts, "%.0f samples x %.0f channels and %.0f poses", e.samples,
                e.channels, e.poses);
  scenes::Diagnostic d = scene.sim.duration_given_at;
  d.problem = scenes::number_text(scene.sim.duration_s) + " s: the outputs would take about " +
              bytes_text(e.bytes) + " of memory (" + counts + "), more than the " +
              bytes_text(limit_bytes) +
              " this process may use (allowed: a shorter sim.duration_s, a lower "
              "sim.sample_rate_hz or render.fps, or a machine with more memory)";
  throw scenes::InputError({std::move(d)});
}

}  // namespace occsim::app
