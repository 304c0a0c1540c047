#!/usr/bin/env bash
# Runs each libFuzzer target of the checked build (clang, address and undefined-behaviour
# sanitizers) for a fixed budget on a seed corpus from the shipped scenes, subjects, pulses and
# bad-input fixtures, and a states.csv, states.npz, sweep.plan, settled state, channels.csv,
# channels.npz and ISO-MME data set as occsim writes them.
# Fails on any crash, hang, leak or sanitizer report; prints each target's executions. Targets
# run side by side, one per core.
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
# A states.csv and a sweep.plan as occsim writes them, from 2 ms of the frontal crash.
./build-checked/occsim run scenes/frontal_belted.toml --out build-checked/corpus/run --no-render \
  --no-plot --set sim.duration_s=0.002 --set output.isomme=true > /dev/null
states=$(seed states build-checked/corpus/run/states.csv)
channels=$(seed channels_csv build-checked/corpus/run/channels.csv)
./build-checked/occsim run scenes/frontal_belted.toml --out build-checked/corpus/run_npz \
  --no-render --no-plot --set sim.duration_s=0.002 --set output.channels_format=npz > /dev/null
archives=$(seed channels_npz build-checked/corpus/run_npz/channels.npz)
cp build-checked/corpus/run_npz/states.npz "$states/"
data_set=build-checked/corpus/run/isomme
isomme=$(seed isomme "$data_set"/*.mme "$data_set"/Channel/*.chn "$data_set"/Channel/*.00[1-3] \
  "$data_set"/Channel/*.05[0-9])
OCCSIM_SETTLE_CACHE=off ./build-checked/occsim settle scenes/frontal_belted.toml \
  --out build-checked/corpus/frontal.settled.toml > /dev/null
settled=$(seed settled_state build-checked/corpus/frontal.settled.toml)
printf 'scene=/abs/scene.toml\nparam=pulse.speed_kmh=20,30,40\nparam=occupant.subject=p5,p95\n' \
  > build-checked/corpus/sweep.plan
plans=$(seed sweep_plan build-checked/corpus/sweep.plan)
printf 'pulse.speed_kmh=20:64:4' > "$plans/range_param"
overrides=$(seed set)
printf 'pulse.speed_kmh=56\noccupant.subject=p95\nsim.duration_s=0.2\n' > "$overrides/run"
printf 'belt.0.slack_m=0.01\nsurface.1.stiffness_N_per_m=2e5\nmesh.0.file=x.obj\n' \
  > "$overrides/indexed"
# One target for its budget; its log is build-checked/TARGET.log. Two at a time on two cores.
fuzz_one() {
  echo "fuzz: $1 for ${seconds} s" >&2
  (cd build-checked && ./fuzz/"$1" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
     -print_final_stats=1 "../$2" 2>"$1.log") || { tail -40 "build-checked/$1.log" >&2; return 1; }
}
export -f fuzz_one
export seconds
targets=(scene_fuzzer "$scenes" set_fuzzer "$overrides" anthropometry_fuzzer "$subjects"
         pulse_table_fuzzer "$pulses" states_fuzzer "$states" sweep_plan_fuzzer "$plans"
         settled_state_fuzzer "$settled" isomme_fuzzer "$isomme" channels_csv_fuzzer "$channels"
         channels_npz_fuzzer "$archives")
printf '%s\0' "${targets[@]}" | xargs -0 -n 2 -P "$(nproc)" bash -c 'fuzz_one "$@"' _
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  executed=$(grep -E "stat::number_of_executed_units" "build-checked/${targets[i]}.log")
  echo "${targets[i]}: $executed" >&2
done
