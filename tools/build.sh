#!/usr/bin/env bash
# Configures and builds one build tree: tools/build.sh [release|asan] (default release).
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-release}
case "$kind" in
  release) flags=(-DCMAKE_BUILD_TYPE=Release -DB747SIM_WERROR=ON) ;;
  # no -Werror here: GCC 12's -Wmaybe-uninitialized misfires inside Eigen under the sanitizers.
  # -g1 (line tables only): reports keep file:line, and the tree is a fraction of full -g's 2.6 GB,
  # which once filled a CI machine's disk.
  asan) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
               -DB747SIM_SANITIZE=ON -DB747SIM_WERROR=OFF) ;;
  *) echo "usage: tools/build.sh [release|asan]" >&2; exit 2 ;;
esac
cmake -S . -B "build/$kind" -G Ninja "${flags[@]}" >/dev/null
cmake --build "build/$kind" --parallel "$(nproc)"
