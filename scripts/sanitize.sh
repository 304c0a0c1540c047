#!/usr/bin/env bash
# Builds occsim and its whole test suite with AddressSanitizer (leak checking on) and
# UndefinedBehaviorSanitizer, and runs every test; any sanitizer report fails the run.
# Third-party libraries are not instrumented; the leaks they keep for the process's life
# (Mesa's llvmpipe, OpenMPI) are suppressed in scripts/lsan.supp.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build-asan -G "$(command -v ninja >/dev/null && echo Ninja || echo 'Unix Makefiles')" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOCCSIM_SANITIZE=ON -DOCCSIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
ctest --test-dir build-asan --output-on-failure -j2
