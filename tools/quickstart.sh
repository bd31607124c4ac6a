#!/usr/bin/env bash
# Quick start: install what is missing, build, and fly the default scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh release
mkdir -p out
status=0
build/release/app/b747sim scenarios/rudder_runaway.yaml -o out/rudder_runaway.h5 || status=$?
# exit 3 is a flight that diverged: an outcome, recorded in the log (docs/closed-loop.md)
if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then exit "$status"; fi
echo "quickstart: plot it with /usr/bin/python3 tools/plot_run.py out/rudder_runaway.h5 -o out/figures"
