#!/usr/bin/env bash
# Configure and build one flavour of asbal: build.sh release|debug  (debug = ASan + UBSan).
set -euo pipefail
cd "$(dirname "$0")/.."
flavour=${1:-release}
case "$flavour" in
  release) type=Release ;;
  debug) type=Debug ;;
  *) echo "build.sh: expected 'release' or 'debug', got '$flavour'" >&2; exit 2 ;;
esac
jobs=$(nproc)
cmake -S . -B "build/$flavour" -G Ninja -DCMAKE_BUILD_TYPE="$type" > /dev/null
cmake --build "build/$flavour" -j "$jobs"
