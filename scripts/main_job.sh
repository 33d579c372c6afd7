#!/usr/bin/env bash
# Set up, build (release) and run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release
./build/release/asbal rheology tables --out out/rheology
