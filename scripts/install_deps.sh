#!/usr/bin/env bash
# Installs the Debian 12 packages occsim builds and tests with (run as root on a fresh machine).
# Does nothing when every package is already installed, so repeated runs cost a second.
#   bash scripts/install_deps.sh [--checked]   (--checked: also clang, for the checked build)
set -euo pipefail

packages=(
  build-essential cmake pkg-config   # compiler, build system, package lookup
  libeigen3-dev                      # body/: linear algebra
  libbullet-dev                      # engine/: btMultiBody (bullet-float64 pkg-config module)
  libtomlplusplus-dev                # scenes/: scene and anthropometry files
  nlohmann-json3-dev                 # app/: JSON output
  libcli11-dev                       # app/: command line
  libdragonbox-dev                   # app/: shortest digits of channels.csv's and states.csv's numbers
  doctest-dev                        # tests/
  libbenchmark-dev                   # benchmarks/
  libosmesa6-dev                     # render/: off-screen OpenGL (llvmpipe)
  libpng-dev                         # render/: PNG frames
  zlib1g-dev                         # scenes/: packed words
  libdeflate-dev                     # app/: CRC-32 of channels.npz entries (carry-less multiply)
  libassimp-dev                      # render/: mesh assets (OBJ, glTF) and glTF export
  libstb-dev fonts-dejavu-core       # render/: stb_truetype captions with the DejaVu font
  libopenmpi-dev openmpi-bin         # app/: sweeps over MPI ranks
  python3-matplotlib                 # app/: plots, drawn by Debian's /usr/bin/python3
  pybind11-dev python3-pybind11      # python/: the occsim module
  python3-dev python3-numpy python3-pytest  # python/: headers, arrays, tests
)
if [ "${1:-}" = "--checked" ]; then
  # scripts/checked_build.sh: clang, and the sanitizer and libFuzzer runtimes (only recommended
  # by clang, so not installed with --no-install-recommends unless named)
  packages+=(clang libclang-rt-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install_deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
