// Speedup of `occsim sweep --jobs 2` over `--jobs 1` on a 12-case frontal_belted speed sweep
// (target at least 1.8 on 2 cores), and the per-case overhead beyond the simulation itself
// (process start, scene parsing, assembly, writing the run folder), from each case's
// summary.json wall_time_s. Prints the figures; run from the build tree after building occsim.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace fs = std::filesystem;

namespace {

double sweep_seconds(int jobs, const fs::path& dir) {
  fs::remove_all(dir);
  const std::string command = std::string(OCCSIM_BINARY) + " sweep " + OCCSIM_SOURCE_DIR +
                              "/scenes/frontal_belted.toml --param pulse.speed_kmh=20:64:4 "
                              "--no-plot --jobs " +
                              std::to_string(jobs) + " --out " + dir.string() +
                              " 2>/dev/null >/dev/null";
  const auto start = std::chrono::steady_clock::now();
  if (std::system(command.c_str()) != 0)
    std::fprintf(stderr, "sweep failed: %s\n", command.c_str());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main() {
  const fs::path dir = fs::temp_directory_path() / "occsim_sweep_benchmark";
  const double one = sweep_seconds(1, dir);
  double simulated = 0;
  int cases = 0;
  for (const auto& e : fs::directory_iterator(dir / "cases")) {
    if (!fs::exists(e.path() / "summary.json")) continue;
    std::ifstream in(e.path() / "summary.json");
    simulated += nlohmann::json::parse(in)["wall_time_s"].get<double>();
    ++cases;
  }
  const double two = sweep_seconds(2, dir);
  std::printf("12-case sweep: --jobs 1 %.2f s, --jobs 2 %.2f s, speedup %.2f (target 1.8)\n", one,
              two, one / two);
  std::printf(
      "per case: %.0f ms in all, %.0f ms simulating and post-processing, %.0f ms overhead\n",
      1e3 * one / cases, 1e3 * simulated / cases, 1e3 * (one - simulated) / cases);
  fs::remove_all(dir);
}
