// libFuzzer target: a sweep.plan (what a resumed sweep reads) and --param texts are read or
// rejected with an InputError; an accepted plan has at most kMaxSweepCases cases and survives
// the round trip through plan_text unchanged.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/sweep_plan.h"
#include "scenes/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace occsim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const app::SweepPlan plan = app::parse_plan(text, "fuzz.plan");
    if (plan.case_count() > app::kMaxSweepCases) std::abort();
    const std::string written = app::plan_text(plan);
    if (app::plan_text(app::parse_plan(written, "again.plan")) != written) std::abort();
    // Listing the cases of a large plan would only slow the fuzzer down.
    if (plan.case_count() <= 1000 &&
        plan.cases().size() != static_cast<std::size_t>(plan.case_count()))
      std::abort();
  } catch (const scenes::InputError&) {
  }
  try {
    app::parse_param(text);
  } catch (const scenes::InputError&) {
  }
  return 0;
}
