#!/usr/bin/env bash
# Set up, build (release) and run the main job: Example 1 of the dissertation (150 particles,
# constant-P compression test), outputs in out/example1/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release
./build/release/asbal run examples/example1_150.dat --out out/example1
