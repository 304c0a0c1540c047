#!/usr/bin/env bash
# The glTF export of a crash run, of a run with mesh files (fixed and riding the head, scaled)
# and of a swimming run passes Khronos' glTF validator with 0 errors and 0 warnings.
#   tests/render/gltf_validator_test.sh OCCSIM NODE MODULES SCRATCH
# MODULES: the node_modules folder holding gltf-validator (scripts/install_test_tools.sh).
set -euo pipefail
occsim=$1 node=$2 modules=$3 scratch=$4
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$scratch"
mkdir -p "$scratch"
for scene in scenes/frontal_belted.toml tests/render/meshes/frontal_with_meshes.toml \
             scenes/swim_flutter.toml; do
  run="$scratch/$(basename "$scene" .toml)"
  # 40 ms is enough for every part to move; the frames are not drawn, only states.csv.
  "$occsim" run "$source_dir/$scene" --out "$run" --no-render --no-plot \
    --set sim.duration_s=0.04 >/dev/null
  "$occsim" export "$run" >/dev/null
  NODE_PATH="$modules" "$node" "$source_dir/tests/render/gltf_validator.js" "$run/run.glb"
done
