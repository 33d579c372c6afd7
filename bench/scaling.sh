#!/usr/bin/env bash
# Two threads against one (elastic mode) on this machine, three ways, so that what the machine gives
# can be told from what the code makes of it. Usage (from the repository root, after building build/p):
#   bench/scaling.sh [N]                  default N: 100000
# Environment: ASBAL (default build/p/asbal), DIR (packings, default packings), ROUNDS (default 6),
#   CYCLES (cycles per run, default 500).
# 1. Alternating runs, each in its own process: one thread, then two.
# 2. The machine's own ceiling: one one-thread run alone, then two of them at once, pinned one to each
#    core (their summed rate is what two independent workers get from these two cores); then the
#    two-thread run, whose share of that sum is the parallel efficiency of the code.
# 3. One engine alternating its thread count every 100 cycles (`asbal bench --interleave`), so that
#    both counts run under the same conditions of a machine whose speed changes by the second.
set -euo pipefail

ASBAL=${ASBAL:-build/p/asbal}
DIR=${DIR:-packings}
ROUNDS=${ROUNDS:-6}
CYCLES=${CYCLES:-500}
N=${1:-100000}
[ -x "$ASBAL" ] || { echo "scaling: $ASBAL not found (build it: cmake --build build/p --target asbal_cli)" >&2; exit 1; }
"$ASBAL" bench --write-packing --n "$N" --packing-dir "$DIR" >/dev/null

rate() {  # threads [taskset cpu] -> million particle-cycles per second
  local pin=()
  [ $# -gt 1 ] && pin=(taskset -c "$2")
  "${pin[@]}" "$ASBAL" bench --n "$N" --mode elastic --threads "$1" --cycles "$CYCLES" --warmup 20 --repeats 1 \
    --packing-dir "$DIR" | tail -1 | awk '{print $6}'
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }
median() { tr ' ' '\n' | grep . | sort -g | awk '{v[NR] = $1} END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "N = $N, elastic, $CYCLES cycles a run, $ROUNDS rounds ($(date -u '+%F %H:%M UTC'))"
echo "round  1 thread  2 threads  2/1    | 1 alone  two at once (core 0 + core 1)  2 threads  2/alone  at-once/alone  2/at-once"
alt=() eff=() solo=()
for r in $(seq "$ROUNDS"); do
  one=$(rate 1)
  two=$(rate 2)
  alone=$(rate 1)
  tmp=$(mktemp -d)
  rate 1 0 >"$tmp/0" &
  rate 1 1 >"$tmp/1" &
  wait
  c0=$(cat "$tmp/0") c1=$(cat "$tmp/1")
  rm -r "$tmp"
  both=$(awk -v a="$c0" -v b="$c1" 'BEGIN { printf "%.3f", a + b }')
  two2=$(rate 2)
  alt+=("$(ratio "$two" "$one")") solo+=("$(ratio "$two2" "$alone")") eff+=("$(ratio "$two2" "$both")")
  printf "%5d  %8s  %9s  %5s  | %7s  %6s + %6s = %7s           %9s  %7s  %13s  %9s\n" "$r" "$one" "$two" \
    "$(ratio "$two" "$one")" "$alone" "$c0" "$c1" "$both" "$two2" "$(ratio "$two2" "$alone")" \
    "$(ratio "$both" "$alone")" "$(ratio "$two2" "$both")"
done
echo "medians: 2/1 (alternating) $(echo "${alt[*]}" | median); 2/alone $(echo "${solo[*]}" | median);" \
     "2 threads / two one-thread runs at once $(echo "${eff[*]}" | median)"
"$ASBAL" bench --n "$N" --mode elastic --threads 1,2 --interleave 100 --rounds $((ROUNDS * 5)) --packing-dir "$DIR"
