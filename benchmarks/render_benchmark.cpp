// Frames of frontal_belted at 1280x720: drawing (OSMesa llvmpipe, FXAA, caption) and PNG
// encoding separately, and end to end with encoding on the second thread as occsim run does.
// Target (issue 16): at least 60 frames per second end to end on 2 cores.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "app/run_painter.h"
#include "engine/simulation.h"
#include "io/process_memory.h"
#include "render/png_writer.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"

namespace {

using namespace occsim;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

// frontal_belted simulated once, its poses at 1000 frames per simulated second.
struct Run {
  scenes::Scene scene =
      scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml", {});
  std::vector<render::Mesh> meshes = app::load_scene_meshes(scene);
  std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  engine::RunResult result = engine::simulate(*a->world, a->elements, a->settings);
};

Run& run() {
  static Run r;
  return r;
}

void DrawFrame(benchmark::State& state) {
  Run& r = run();
  app::RunPainter painter(r.scene, r.meshes, r.a->model, r.a->articulation, r.result.poses.front(),
                          kWidth, kHeight, "side");
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(painter.paint(r.result.poses[i++ % r.result.poses.size()]));
}
BENCHMARK(DrawFrame)->Unit(benchmark::kMillisecond);

void EncodePng(benchmark::State& state) {
  Run& r = run();
  app::RunPainter painter(r.scene, r.meshes, r.a->model, r.a->articulation, r.result.poses.front(),
                          kWidth, kHeight, "side");
  const std::vector<std::uint8_t> frame = painter.paint(r.result.poses[100]);
  const std::string path = (std::filesystem::temp_directory_path() / "occsim_bench.png").string();
  for (auto _ : state) render::write_png(path, frame, kWidth, kHeight);
}
BENCHMARK(EncodePng)->Unit(benchmark::kMillisecond);

// All 201 frames of the run, as occsim run renders them; reports frames per second.
void RenderRunFrames(benchmark::State& state) {
  Run& r = run();
  const std::string dir = (std::filesystem::temp_directory_path() / "occsim_bench_frames").string();
  for (auto _ : state)
    app::render_frames(r.scene, r.meshes, r.a->model, r.a->articulation, r.result.poses, dir,
                       kWidth, kHeight, "side");
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(r.result.poses.size() * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(RenderRunFrames)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  occsim::io::keep_freed_memory_for_reuse();  // as occsim's main does
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
