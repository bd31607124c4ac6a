#!/usr/bin/env bash
# Configures and builds one build tree: tools/build.sh [release|asan] (default release).
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-release}
case "$kind" in
  release) flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DB747SIM_SANITIZE=ON) ;;
  *) echo "usage: tools/build.sh [release|asan]" >&2; exit 2 ;;
esac
cmake -S . -B "build/$kind" -G Ninja -DB747SIM_WERROR=ON "${flags[@]}" >/dev/null
cmake --build "build/$kind" --parallel "$(nproc)"
