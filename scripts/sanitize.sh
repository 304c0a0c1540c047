#!/usr/bin/env bash
# Runs the test suite in the checked build (AddressSanitizer with leak checking,
# UndefinedBehaviorSanitizer); any sanitizer report fails the run. The three speed sweeps of the
# frontal scenes (20, 40 and 64 km/h, belted and with the airbag) run in the Release suite only:
# they repeat, at other speeds, code every other crash test takes through the sanitizers, and
# took 2.2 of the checked suite's 14.6 minutes. Likewise huston17's spacewalk and swimming runs
# (540 000 steps, the hanavan15 runs they compare with included): their code is the crash
# scenes' with huston17, which the checked suite runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/checked_build.sh
source scripts/sanitizer_env.sh
ctest --test-dir build-checked --output-on-failure -j"$(nproc)" -E "from 20 to 64 km/h|^over 20-64 km/h|^huston17 maneuvers"
