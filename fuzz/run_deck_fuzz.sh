#!/usr/bin/env bash
# Build the deck-parser fuzz target with clang (libFuzzer + ASan + UBSan) and run it for a bounded
# time, starting from the shipped decks. Usage: fuzz/run_deck_fuzz.sh [seconds]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
out=build/fuzz
mkdir -p "$out/corpus"
cp examples/*.dat "$out/corpus/"
clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I src -isystem /usr/include/eigen3 \
  fuzz/deck_parser_fuzz.cpp src/deck/lexer.cpp src/deck/commands.cpp src/deck/parser.cpp \
  -lfmt -o "$out/deck_parser_fuzz"
"$out/deck_parser_fuzz" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
  -artifact_prefix="$out/" "$out/corpus" 2>&1 | tail -n 5
