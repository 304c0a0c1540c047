#!/usr/bin/env bash
# Builds the test suite in build-strict/ against a copy of doctest whose Approx is relative
# (default scale 0 instead of 1), runs it and lists the checks that fail there: those whose
# stated tolerance holds only as doctest's absolute margin for values below 1 (docs/testing.md).
# Checks against exactly 0 fail there too (|a - 0| < e * |a| never holds) and are left out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
strict=build-strict
mkdir -p "$strict/doctest/doctest"
header="$strict/doctest/doctest/doctest.h"
{
  echo '#pragma GCC system_header'
  # The user's Approx turns relative; doctest's own timeout checks keep their scale of 1.
  sed -e 's/        , m_scale(1.0)/        , m_scale(0.0)/' \
      -e 's/Approx(currentTest->m_timeout).epsilon(DBL_EPSILON)/&.scale(1)/' \
      -e 's/Approx(seconds).epsilon(DBL_EPSILON)/&.scale(1)/' \
      -e 's/if(Approx(in.m_timeout) != 0)/if(Approx(in.m_timeout).scale(1) != 0)/' \
      /usr/include/doctest/doctest.h
} > "$header"
grep -q 'm_scale(0.0)' "$header" || { echo "doctest's Approx changed: update this script" >&2; exit 1; }
cmake -S . -B "$strict" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="-I$PWD/$strict/doctest" >/dev/null
cmake --build "$strict" -j"$(nproc)"
found=$(ctest --test-dir "$strict" -j"$(nproc)" --output-on-failure 2>&1 |
  grep -A1 ': ERROR: ' | grep -v -e '^--$' | paste - - |
  grep -v -E 'values: CHECK\( -?0 == Approx\( -?0 \) \)' | sort -u || true)
if [ -z "$found" ]; then
  echo "every check holds its tolerance relatively (or compares with exactly 0)"
else
  printf '%s\n' "$found"
  exit 1
fi
