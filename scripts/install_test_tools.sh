#!/usr/bin/env bash
# Installs the test tools that are not Debian packages: Khronos' glTF validator (the npm package
# gltf-validator, pinned) into build/tools/node_modules, where tests/CMakeLists.txt finds it.
# Node.js and npm come from Debian when the machine has none. Does nothing when it is there.
#   bash scripts/install_test_tools.sh
set -euo pipefail
cd "$(dirname "$0")/.."
version=2.0.0-dev.3.10
if [ -f "build/tools/node_modules/gltf-validator/package.json" ] &&
   grep -q "\"version\": \"$version\"" build/tools/node_modules/gltf-validator/package.json; then
  exit 0
fi
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "install_test_tools: installing Debian's nodejs and npm" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends nodejs npm
fi
mkdir -p build/tools
npm install --prefix build/tools --no-audit --no-fund --no-save --silent \
  "gltf-validator@$version"
