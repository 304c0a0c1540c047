#!/usr/bin/env bash
# Runs the whole test suite in the checked build (AddressSanitizer with leak checking,
# UndefinedBehaviorSanitizer); any sanitizer report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/checked_build.sh
source scripts/sanitizer_env.sh
ctest --test-dir build-checked --output-on-failure -j"$(nproc)"
