#!/usr/bin/env bash
# Runs each libFuzzer target of the checked build (clang, address and undefined-behaviour
# sanitizers) for a fixed budget on a seed corpus from the shipped scenes, subjects, pulses and
# bad-input fixtures. Fails on any crash, hang, leak or sanitizer report.
#   bash scripts/fuzz.sh [seconds per target, default 30]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
bash scripts/checked_build.sh
source scripts/sanitizer_env.sh
seed() {  # seed corpus folder for one target
  local dir="build-checked/corpus/$1"; shift
  rm -rf "$dir"; mkdir -p "$dir"
  for f in "$@"; do cp "$f" "$dir/$(echo "$f" | tr '/' '_')"; done
  echo "$dir"
}
scenes=$(seed scene scenes/*.toml tests/bad_input/scenes/*.toml)
subjects=$(seed anthropometry assets/subjects/*.toml tests/bad_input/anthropometry/*.toml)
pulses=$(seed pulse_table assets/pulses/*.csv)
for run in "scene_fuzzer $scenes" "anthropometry_fuzzer $subjects" "pulse_table_fuzzer $pulses"; do
  set -- $run
  log="build-checked/$1.log"
  echo "fuzz: $1 for ${seconds} s" >&2
  (cd build-checked && ./fuzz/"$1" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
     -print_final_stats=1 "../$2" 2>"$1.log") || { tail -40 "$log" >&2; exit 1; }
  grep -E "stat::number_of_executed_units" "$log" >&2
done
