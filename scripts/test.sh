#!/usr/bin/env bash
# Everything CI checks (.ci/run): installs the dependencies, builds the Release program and runs
# the whole test suite and occsim validate, then the whole suite again in the checked build (AddressSanitizer,
# UndefinedBehaviorSanitizer, leak checking), then each parser's fuzz target for a fixed budget.
#   bash scripts/test.sh [fuzz seconds per target, default 30]
# 16-26 min on a clean clone on 2 cores once the packages are installed; the Release suite alone is
#   bash scripts/build.sh && ctest --test-dir build --output-on-failure -j2
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_test_tools.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# The validation table (docs/validation.md), with its report and plots in build/validate.
./build/occsim validate --out build/validate
bash scripts/sanitize.sh
bash scripts/fuzz.sh "${1:-30}"
