#!/usr/bin/env bash
# Where the crash event's work goes, in instructions: the main job (occsim run of frontal_belted,
# 2000 steps from the settled state, channels.npz, no frames or plots) under valgrind's callgrind,
# which counts the instructions each function executes with what it calls. Counts do not drift
# with the machine's load as timings do (a change of a few per cent shows in one run each), but
# they do not see caches or memory stalls: read them beside engine_benchmark's times. Prints the
# event's instructions (engine::simulate) against the bare multibody step's (World::step: Bullet's
# articulated-body algorithm and the state read back, what FreeBodyBare times), their ratio, and
# the force elements' and the recorder's shares. Needs a Release build (bash scripts/build.sh) and
# valgrind (apt-get install valgrind: not an occsim dependency).
#   bash benchmarks/instruction_counts.sh
set -euo pipefail
cd "$(dirname "$0")/.."
occsim=build/occsim
[ -x "$occsim" ] || { echo "no $occsim: build first (bash scripts/build.sh)" >&2; exit 2; }
if ! command -v valgrind > /dev/null || ! command -v callgrind_annotate > /dev/null; then
  echo "valgrind is not installed (apt-get install valgrind): no instruction counts"
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(run scenes/frontal_belted.toml --no-render --no-plot --set output.channels_format=npz
      --out "$work/run")
"$occsim" "${args[@]}" > /dev/null  # settles into the settle cache, so the counted run does not
valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" "$occsim" "${args[@]}" \
  > /dev/null 2> "$work/valgrind.log"
callgrind_annotate --inclusive=yes "$work/callgrind.out" | /usr/bin/python3 -c '
import re, sys
rows = {}
for line in sys.stdin:
    m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+\S*?:(occsim::\S+?)\(", line)
    if m and m.group(2) not in rows:
        rows[m.group(2)] = int(m.group(1).replace(",", ""))
event = rows["occsim::engine::simulate"]
bare = rows["occsim::engine::World::step"]
print("frontal_belted event, 2000 steps, instructions (callgrind)")
print(f"  event (engine::simulate):                {event / 1e6:8.1f} M  ({event / 2000 / 1e3:.1f} k a step)")
print(f"  bare multibody step (World::step):       {bare / 1e6:8.1f} M")
print(f"  event / bare step:                       {event / bare:8.3f}  (the timed target: <= 1.6)")
for name, label in [("occsim::engine::Contacts::add_loads", "contacts:"),
                    ("occsim::restraints::Belts::add_loads", "belts:"),
                    ("occsim::engine::Recorder::sample", "recorder:"),
                    ("occsim::engine::PassiveJoints::add_loads", "passive joints:")]:
    n = rows.get(name, 0)
    print(f"  {label:40} {n / 1e6:8.1f} M  ({100 * n / event:4.1f} % of the event)")
'
