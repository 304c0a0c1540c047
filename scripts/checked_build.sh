#!/usr/bin/env bash
# Configures and builds the checked build in ./build-checked: clang, AddressSanitizer with leak
# checking, UndefinedBehaviorSanitizer and libFuzzer coverage over the whole program, its tests
# and the fuzz targets. -O1 with line tables only: a third of g++ -O2 -g's build time on 2 cores,
# and sanitizer reports still name file and line.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh --checked
cmake -S . -B build-checked -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DOCCSIM_SANITIZE=ON \
  -DOCCSIM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-checked -j"$(nproc)"
