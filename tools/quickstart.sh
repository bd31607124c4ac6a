#!/usr/bin/env bash
# Quick start: install what is missing, build, and fly the default scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh release
mkdir -p out
build/release/app/b747sim scenarios/rudder_runaway.yaml -o out/rudder_runaway.h5
