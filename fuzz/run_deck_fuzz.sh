#!/usr/bin/env bash
# Build the deck fuzz targets with clang (libFuzzer + ASan + UBSan) and run each for a bounded time,
# starting from the shipped decks:
#   deck_parser_fuzz  parse_deck on any bytes
#   deck_run_fuzz     a parsed deck run by the interpreter on a small budget (500 cycles, 64 particles)
# Usage: fuzz/run_deck_fuzz.sh [seconds [runs]]   (default 60 s each; runs > 0: stop after that many
# executions instead, e.g. fuzz/run_deck_fuzz.sh 36000 1000000 for the closing note's 10^6)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
runs=${2:-0}
out=build/fuzz
mkdir -p "$out/corpus_parser" "$out/corpus_run"
cp examples/*.dat "$out/corpus_parser/"
cp examples/*.dat "$out/corpus_run/"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I src
       -isystem /usr/include/eigen3)
# Both targets link the library's sources compiled here (not the CMake objects: those are g++'s,
# without the fuzzer's coverage); the parser reaches the temperature laws, and they the rheology.
objs="$out/run_objs"
mkdir -p "$objs"
srcs=(src/rheology/*.cpp src/plot/*.cpp src/dem/*.cpp src/deck/*.cpp)
pids=()
for s in "${srcs[@]}"; do
  o="$objs/$(echo "$s" | tr / _).o"
  if [ ! -f "$o" ] || [ "$s" -nt "$o" ] || [ -n "$(find src -name '*.hpp' -newer "$o" -print -quit)" ]; then
    clang++ "${flags[@]/-fsanitize=fuzzer,address,undefined/-fsanitize=fuzzer-no-link,address,undefined}" -fopenmp \
      $(pkg-config --cflags cairo) -c "$s" -o "$o" &
    pids+=($!)
    if [ "${#pids[@]}" -ge "$(nproc)" ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
  fi
done
for p in "${pids[@]}"; do wait "$p"; done
for t in deck_parser_fuzz deck_run_fuzz; do
  clang++ "${flags[@]}" -fopenmp "fuzz/$t.cpp" "$objs"/*.o $(pkg-config --libs cairo) -lfmt -lnlopt -o "$out/$t"
done
# the run target's scratch folders (one a process: temp_directory_path()) in one place, removed after
scratch="$out/tmp"
rm -rf "$scratch"
mkdir -p "$scratch"
limit=(-max_total_time="$seconds")
[ "$runs" -gt 0 ] && limit=(-runs="$runs")
for t in deck_parser_fuzz deck_run_fuzz; do
  corpus="$out/corpus_${t#deck_}"
  corpus="${corpus%_fuzz}"
  echo "== $t =="
  TMPDIR="$scratch" "$out/$t" "${limit[@]}" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$out/$t-" "$corpus" 2>&1 | tail -n 4
done
rm -rf "$scratch"
