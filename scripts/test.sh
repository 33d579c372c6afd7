#!/usr/bin/env bash
# Set up, build, and run every test: the release build, then the sanitizer (ASan + UBSan) build.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
for flavour in release debug; do
  ./scripts/build.sh "$flavour"
  echo "== tests ($flavour) =="
  ctest --test-dir "build/$flavour" --output-on-failure -j "$(nproc)"
done
echo "== benchmarks, once each on a small size (release) =="
for b in build/release/bench/*; do
  if [ -f "$b" ] && [ -x "$b" ]; then "$b" --benchmark_min_time=0.01 --benchmark_filter='/512$|Small' > /dev/null; fi
done
mkdir -p out
build/release/asbal bench --n 512 --mode all --threads 1,2 --cycles 50 --warmup 5 --repeats 1 \
  --packing-dir out/bench-smoke > out/bench-smoke.log 2>&1 || { cat out/bench-smoke.log; exit 1; }
ASBAL=build/release/asbal DIR=out/bench-smoke ROUNDS=1 CYCLES=20 bench/scaling.sh 512 > out/scaling-smoke.log 2>&1 \
  || { cat out/scaling-smoke.log; exit 1; }
PYTHONPATH=build/release/python /usr/bin/python3 bench/python/sweep_bench.py --hold 2000 > out/sweep-bench-smoke.log 2>&1 \
  || { cat out/sweep-bench-smoke.log; exit 1; }
echo "== deck fuzzing: the parser and the interpreter, 30 s each (libFuzzer) =="
./fuzz/run_deck_fuzz.sh 30
echo "all tests passed"
