#!/usr/bin/env bash
# Side by side in one call: occsim's FrontalBeltedEvent (2000 steps of the belted frontal crash,
# dt 1e-4 s, with contacts, belts, joints, recording and criteria) and its FreeBodyBare step,
# against MuJoCo 2.2.2 stepping the peer seated body (benchmarks/peers/) for the same 2000 steps
# at the same dt. Rounds alternate occsim and MuJoCo; the ratios are taken round by round and
# their medians printed. Needs a Release build (bash scripts/build.sh) and, for MuJoCo,
# mujoco-testspeed (apt-get install libmujoco-samples: not an occsim dependency).
#   bash benchmarks/mujoco_compare.sh [rounds, default 5]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-5}"
bench=build/benchmarks/engine_benchmark
model=benchmarks/peers/hanavan15_mujoco.xml
[ -x "$bench" ] || { echo "no $bench: build first (bash scripts/build.sh)" >&2; exit 2; }
if ! command -v mujoco-testspeed > /dev/null; then
  echo "mujoco-testspeed is not installed (apt-get install libmujoco-samples): no MuJoCo figures"
  "$bench" --benchmark_filter='^(FreeBodyBare|FrontalBeltedEvent)$'
  exit 0
fi
results=$(mktemp)
trap 'rm -f "$results"' EXIT
for ((r = 1; r <= rounds; ++r)); do
  "$bench" --benchmark_filter='^(FreeBodyBare|FrontalBeltedEvent)$' --benchmark_format=json \
    2>/dev/null | /usr/bin/python3 -c '
import json, sys
b = {x["name"]: x for x in json.load(sys.stdin)["benchmarks"]}
scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
t = lambda n: b[n]["real_time"] * scale[b[n]["time_unit"]]
print("occsim", t("FrontalBeltedEvent"), t("FreeBodyBare"))' >> "$results"
  mujoco-testspeed "$model" 2000 1 0 | awk '/Time per step/ {print "mujoco", $5 * 1e-3 * 2000}' \
    >> "$results"
done
/usr/bin/python3 - "$results" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
occ = [(float(r[1]), float(r[2])) for r in rows if r[0] == "occsim"]
mj = [float(r[1]) for r in rows if r[0] == "mujoco"]
med = statistics.median
print(f"rounds: {len(occ)}, medians")
print(f"occsim FrontalBeltedEvent, 2000 steps:  {1e3 * med(e for e, _ in occ):8.1f} ms "
      f"({1e6 * med(e for e, _ in occ) / 2000:.1f} us a step)")
print(f"occsim FreeBodyBare step:               {1e6 * med(b for _, b in occ):8.1f} us")
print(f"MuJoCo 2.2.2 peer model, 2000 steps:    {1e3 * med(mj):8.1f} ms "
      f"({1e6 * med(mj) / 2000:.1f} us a step)")
print(f"event step / bare step (target <= 1.6): {med(e / 2000 / b for e, b in occ):8.2f}")
print(f"MuJoCo / occsim event (target >= 4):    {med(m / e for (e, _), m in zip(occ, mj)):8.2f}")
PY
