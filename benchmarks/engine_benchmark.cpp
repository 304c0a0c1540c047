// Cost of one time step of the articulated body (dt = 1e-4 s). The reference is the bare
// 15-link spherical chain measured in the same run (FreeBodyBare; 8.9 us/step in the shared
// platform facts; on this project's machines 11.2 us through Bullet's multibody world, 8.6 us
// stepped on its own as occsim does now, engine/articulated_step.h).
#include <benchmark/benchmark.h>

#include "engine/simulation.h"
#include "post/crash_report.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"

namespace {

using namespace occsim;

// Steps an assembled scene: one benchmark iteration is one time step, so Time is us per step.
void step_scene(benchmark::State& state, const std::vector<std::string>& sets,
                const std::string& toml = "") {
  const scenes::Scene scene = scenes::parse_scene(toml, "benchmark.toml", sets);
  std::unique_ptr<scenes::Assembly> a = scenes::assemble(scene);
  engine::Loads loads = engine::Loads::zero(a->articulation.links.size());
  for (auto _ : state) {
    loads.clear();
    for (auto& e : a->elements) e->add_loads(a->world->state(), loads);
    a->world->step(loads);
  }
}

// The free body alone: Bullet's dynamics plus reading the state, no forces, no colliders.
void FreeBodyBare(benchmark::State& state) {
  step_scene(state, {"sim.colliders=false", "sim.gravity_mps2=[0, 0, 0]"});
}
BENCHMARK(FreeBodyBare)->Unit(benchmark::kMicrosecond);

// The free body with one Hanavan-shaped collider per segment (placed with its segment each step;
// Bullet's collision detection is not run: occsim's contacts are its own).
void FreeBodyWithColliders(benchmark::State& state) {
  step_scene(state, {"sim.colliders=true", "sim.gravity_mps2=[0, 0, 0]"});
}
BENCHMARK(FreeBodyWithColliders)->Unit(benchmark::kMicrosecond);

// Gravity, passive resistance at all 14 joints and colliders: a falling relaxed body.
void PassiveBodyUnderGravity(benchmark::State& state) { step_scene(state, {}); }
BENCHMARK(PassiveBodyUnderGravity)->Unit(benchmark::kMicrosecond);

// Every joint driven (the spacewalk setting) plus drag on all 15 segments (swimming).
void DrivenSwimmer(benchmark::State& state) {
  step_scene(state,
             {"motion.hold_other_joints=true", "drag.enabled=true", "sim.gravity_mps2=[0, 0, 0]"});
}
BENCHMARK(DrivenSwimmer)->Unit(benchmark::kMicrosecond);

// Returns frontal_belted (or another scene below scenes/) assembled (with `sets`), and the
// settings that settle it (no event after t = 0).
std::unique_ptr<scenes::Assembly> frontal_belted(engine::SimulationSettings& settle,
                                                 const std::vector<std::string>& sets = {},
                                                 const std::string& scene = "frontal_belted") {
  const std::string path = std::string(OCCSIM_SOURCE_DIR) + "/scenes/" + scene + ".toml";
  std::unique_ptr<scenes::Assembly> a = scenes::assemble(scenes::read_scene_file(path, sets));
  settle = a->settings;
  settle.duration_s = a->world->time_step_s();
  return a;
}

// The main job: the 200 ms frontal_belted event at 0.1 ms steps, recording all channels at
// 10 kHz and computing the filtered channels and criteria, headless, from an occupant already
// settled in the seat (settling is timed apart). Issue 16's target: at most 1.6 times
// FreeBodyBare per step, in the same run.
// Simulates the frontal_belted event (with `sets`, or another scene's) from a settled occupant,
// with its criteria.
void belted_event(benchmark::State& state, const std::vector<std::string>& sets,
                  const std::string& scene = "frontal_belted") {
  for (auto _ : state) {
    state.PauseTiming();
    engine::SimulationSettings settle;
    std::unique_ptr<scenes::Assembly> a = frontal_belted(settle, sets, scene);
    engine::simulate(*a->world, a->elements, settle);
    a->world->set_time(0);
    engine::SimulationSettings event = a->settings;
    event.settle_max_s = 0;
    state.ResumeTiming();
    engine::RunResult r = engine::simulate(*a->world, a->elements, event);
    post::add_crash_channels(r.channels);
    benchmark::DoNotOptimize(r);
  }
}

void FrontalBeltedEvent(benchmark::State& state) { belted_event(state, {}); }
BENCHMARK(FrontalBeltedEvent)->Unit(benchmark::kMillisecond);

// The same event with the webbing tied at every ring and body point (the belt as fixed
// springs, no sliding): what the sliding webbing costs.
void FrontalBeltedEventTiedWebbing(benchmark::State& state) {
  std::vector<std::string> sets;
  for (int j = 0; j < 7; ++j)
    sets.push_back("belt.0.through." + std::to_string(j) + ".slides=false");
  belted_event(state, sets);
}
BENCHMARK(FrontalBeltedEventTiedWebbing)->Unit(benchmark::kMillisecond);

// The same event without the chest's compliance (the sternum point rigid).
void FrontalBeltedEventRigidChest(benchmark::State& state) {
  belted_event(state, {"chest.enabled=false"});
}
BENCHMARK(FrontalBeltedEventRigidChest)->Unit(benchmark::kMillisecond);

// The same event with Huston's 17 segments (occupant.model = huston17): what the neck and the
// middle torso cost against FrontalBeltedEvent (hanavan15) of the same run.
void FrontalBeltedEventHuston17(benchmark::State& state) {
  belted_event(state, {"occupant.model=huston17"});
}
BENCHMARK(FrontalBeltedEventHuston17)->Unit(benchmark::kMillisecond);

// The same event with the passenger airbag of frontal_belted_airbag: what the bag costs.
void FrontalBeltedAirbagEvent(benchmark::State& state) {
  belted_event(state, {}, "frontal_belted_airbag");
}
BENCHMARK(FrontalBeltedAirbagEvent)->Unit(benchmark::kMillisecond);

// Settling frontal_belted's occupant into the seat before the pulse (1.04 s of dynamics).
void FrontalBeltedSettling(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    engine::SimulationSettings settle;
    std::unique_ptr<scenes::Assembly> a = frontal_belted(settle);
    state.ResumeTiming();
    benchmark::DoNotOptimize(engine::simulate(*a->world, a->elements, settle));
  }
}
BENCHMARK(FrontalBeltedSettling)->Unit(benchmark::kMillisecond);

// Assembling frontal_belted from its parsed scene: the body, its seating (the feet rested on the
// toe pan and floor by a search over knee and ankle), the world and the force elements. A run
// that starts from a cached settled state skips the seating search.
void FrontalBeltedAssembly(benchmark::State& state) {
  const scenes::Scene scene =
      scenes::read_scene_file(std::string(OCCSIM_SOURCE_DIR) + "/scenes/frontal_belted.toml", {});
  for (auto _ : state) benchmark::DoNotOptimize(scenes::assemble(scene));
}
BENCHMARK(FrontalBeltedAssembly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
