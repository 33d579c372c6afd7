#!/usr/bin/env bash
# Throughput of two builds, run alternately (before, after, before, after, ...), each run its own
# process: for every mode, N and thread count, PAIRS alternating pairs; prints each case's rates
# (million particle-cycles per second) and the median of the after/before ratios.
# Usage (from the repository root):
#   bench/compare.sh BEFORE_BINARY AFTER_BINARY
# Environment: DIR (packings, default packings), PAIRS (default 7), NS (default "10000 100000"),
#   MODES (default "elastic binder"), THREADS (default "1 2"), PC (particle-cycles per run, default 1e7).
set -euo pipefail

BEFORE=$1 AFTER=$2
DIR=${DIR:-packings}
PAIRS=${PAIRS:-7}
NS=${NS:-10000 100000}
MODES=${MODES:-elastic binder}
THREADS=${THREADS:-1 2}
PC=${PC:-10000000}
for n in $NS; do "$BEFORE" bench --write-packing --n "$n" --packing-dir "$DIR" >/dev/null; done

rate() {  # binary mode n threads -> Mpart-cyc/s
  local cycles=$((PC / $3))
  "$1" bench --n "$3" --mode "$2" --threads "$4" --cycles "$cycles" --warmup $((cycles / 10 + 5)) --repeats 1 \
    --packing-dir "$DIR" | tail -1 | awk '{print $6}'
}
median() { tr ' ' '\n' | grep . | sort -g | awk '{v[NR] = $1} END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "before: $BEFORE; after: $AFTER; $PAIRS alternating pairs; $(date -u '+%F %H:%M UTC')"
printf "%-8s %7s %3s  %-40s  %-40s  %s\n" mode N thr "before (Mpart-cyc/s)" "after" "median after/before"
for mode in $MODES; do
  for n in $NS; do
    for t in $THREADS; do
      b=() a=() r=()
      for i in $(seq "$PAIRS"); do
        x=$(rate "$BEFORE" "$mode" "$n" "$t")
        y=$(rate "$AFTER" "$mode" "$n" "$t")
        b+=("$x") a+=("$y") r+=("$(awk -v p="$y" -v q="$x" 'BEGIN { printf "%.4f", p / q }')")
      done
      printf "%-8s %7s %3s  %-40s  %-40s  %s\n" "$mode" "$n" "$t" "${b[*]}" "${a[*]}" "$(echo "${r[*]}" | median)"
    done
  done
done
