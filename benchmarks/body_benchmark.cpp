// Designing a subject and computing Hanavan's 31 design-guide positions. Hanavan quotes about a
// second per subject on an IBM 7094 for program APMOD (1964, Chapter IV).
#include <benchmark/benchmark.h>

#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "body/table_iv.h"
#include "scenes/builtin_subjects.h"

namespace {

using namespace occsim;

const body::Anthropometry& p50() {
  static const body::Anthropometry a = scenes::builtin_subject("p50")->anthropometry;
  return a;
}

// One subject's segment design (SUBROUTINE DESIGN).
void DesignOneSubject(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(body::design_body(p50()));
}
BENCHMARK(DesignOneSubject);

// One subject designed and evaluated in all 31 guide positions (program GUIDE for one column).
void DesignSubjectAndAll31Positions(benchmark::State& state) {
  for (auto _ : state) {
    const body::BodyModel model = body::design_body(p50());
    for (int position = 1; position <= body::kGuidePositionCount; ++position) {
      const body::MassProperties mp = body::whole_body_mass_properties(
          model, body::hanavan_pose(model, body::guide_posture(position)));
      benchmark::DoNotOptimize(body::table_iv_entry(model, mp));
    }
  }
}
BENCHMARK(DesignSubjectAndAll31Positions);

// The whole design guide: 5 composite subjects x 31 positions (Table IV).
void DesignGuide(benchmark::State& state) {
  std::vector<body::GuideSubject> subjects;
  for (const std::string& name : scenes::builtin_subject_names())
    subjects.push_back({scenes::percentile_of(name), scenes::builtin_subject(name)->anthropometry});
  for (auto _ : state) benchmark::DoNotOptimize(body::design_guide(subjects));
}
BENCHMARK(DesignGuide);

}  // namespace

BENCHMARK_MAIN();
