#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (address and undefined-behaviour sanitizers) and runs
# each for a fixed budget on a seed corpus from the shipped scenes, subjects, pulses and bad-input
# fixtures. Fails on any crash, hang, leak or sanitizer report.
#   bash scripts/fuzz.sh [seconds per target, default 30]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
bash scripts/install_deps.sh
if ! command -v clang++ >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends clang >/dev/null
fi
cmake -S . -B build-fuzz -G "$(command -v ninja >/dev/null && echo Ninja || echo 'Unix Makefiles')" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DOCCSIM_FUZZ=ON \
  -DOCCSIM_WARNINGS_AS_ERRORS=OFF -DBUILD_TESTING=OFF -DOCCSIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j2 >/dev/null
seed() {  # seed corpus folder for one target
  local dir="build-fuzz/corpus/$1"; shift
  rm -rf "$dir"; mkdir -p "$dir"
  for f in "$@"; do cp "$f" "$dir/$(echo "$f" | tr '/' '_')"; done
  echo "$dir"
}
scenes=$(seed scene scenes/*.toml tests/bad_input/scenes/*.toml)
subjects=$(seed anthropometry assets/subjects/*.toml tests/bad_input/anthropometry/*.toml)
pulses=$(seed pulse_table assets/pulses/*.csv)
for run in "scene_fuzzer $scenes" "anthropometry_fuzzer $subjects" "pulse_table_fuzzer $pulses"; do
  set -- $run
  echo "fuzz: $1 for ${seconds} s" >&2
  (cd build-fuzz && ./fuzz/"$1" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
     -print_final_stats=1 "../$2" 2>"$1.log") || { tail -40 "build-fuzz/$1.log" >&2; exit 1; }
  grep -E "stat::number_of_executed_units" "build-fuzz/$1.log" >&2
done
