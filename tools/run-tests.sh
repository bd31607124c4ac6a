#!/usr/bin/env bash
# Builds and runs the whole test suite: release build (all tests), then ASan+UBSan (unit tests).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh release
ctest --test-dir build/release --output-on-failure --parallel "$(nproc)"
if [ "${B747SIM_SKIP_ASAN:-0}" != 1 ]; then
  tools/build.sh asan
  ctest --test-dir build/asan --output-on-failure --parallel "$(nproc)" -L unit
fi
