#!/usr/bin/env bash
# asbal against LAMMPS (pair_style gran/hooke/history) on the same saved packings, same time step:
# throughput (atom-steps/s, 1 thread, runs alternating) and the mean pressure after the same small
# isotropic strain. Usage (from the repository root, after building build/p):
#   bench/compare_lammps.sh [N ...]            default N: 10000 100000
# Environment: ASBAL (default build/p/asbal), LMP (default lmp), RUNS (alternating runs each, default 2),
#   DIR (packings and logs, default packings), STRAIN_N (packing of the pressure check, default 10000),
#   STRAIN (default -1e-4), STRAIN_STEPS (default 2000).
# Debian 12 ships LAMMPS 20220106 (it reports itself as "29 Sep 2021 - Update 2"), without the
# OPENMP package: the comparison is one thread.
set -euo pipefail

ASBAL=${ASBAL:-build/p/asbal}
LMP=${LMP:-lmp}
RUNS=${RUNS:-2}
DIR=${DIR:-packings}
STRAIN_N=${STRAIN_N:-10000}
STRAIN=${STRAIN:--1e-4}
STRAIN_STEPS=${STRAIN_STEPS:-2000}
HERE=$(cd "$(dirname "$0")" && pwd)
NS=("$@")
[ ${#NS[@]} -gt 0 ] || NS=(10000 100000)

if ! command -v "$LMP" >/dev/null 2>&1; then
  echo "installing Debian's lammps package" >&2
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update -qq && $SUDO apt-get install -y -qq lammps >/dev/null
fi
[ -x "$ASBAL" ] || { echo "compare_lammps: $ASBAL not found (build it: cmake --build build/p --target asbal_cli)" >&2; exit 1; }
mkdir -p "$DIR"
echo "LAMMPS: $("$LMP" -h </dev/null | grep -m1 'Large-scale' | sed 's/.*Simulator - //')" \
     "(package $(dpkg-query -W -f='${Version}' lammps 2>/dev/null || echo '?'))"

# Material of `asbal bench` elastic mode: 6 mm spheres, 2230 kg/m³, kn 2.5e5 N/m, kt = kn/2,
# friction 0.7, restitution 0.5 -> gamma_n = 2 zeta sqrt(kn/meff), meff = m/2; gamma_t = gamma_n/2,
# which is what asbal's stiffness-proportional damping beta = meff gamma_n / kn gives with ks = kn/2.
read -r KN KT GN GT DT <<<"$(awk 'BEGIN { pi = atan2(0, -1); r = 0.003; m = 2230 * 4 / 3 * pi * r^3;
  kn = 2.5e5; e = 0.5; le = log(e); z = -le / sqrt(pi * pi + le * le); gn = 2 * z * sqrt(kn / (m / 2));
  printf "%.17g %.17g %.17g %.17g %.17g\n", kn, kn / 2, gn, gn / 2, 2e-6 }')"

"$ASBAL" bench --write-packing --n "$(IFS=,; echo "${NS[*]}"),$STRAIN_N" --packing-dir "$DIR" >/dev/null

# Each prints "wall-clock-rate CPU-time-rate" (atom-steps/s). The CPU-time rate divides by the CPU
# time the run got: on a machine shared with other work it is the steadier of the two.
lammps_rate() {  # N steps
  local n=$1 steps=$2 log="$DIR/lammps_$1.log"
  "$LMP" -nocite -screen none -log "$log" -in "$HERE/lammps/in.throughput.lmp" -var data "$DIR/packing_$n.data" \
    -var kn "$KN" -var kt "$KT" -var gn "$GN" -var gt "$GT" -var dt "$DT" \
    -var warm $((steps / 5 > 5 ? steps / 5 : 5)) -var steps "$steps" >/dev/null
  awk -v n="$n" -v s="$steps" '/^Loop time of/ { t = $4 } /% CPU use/ { c = $1 + 0 }
    END { printf "%.6g %.6g\n", n * s / t, n * s / (t * c / 100) }' "$log"
}
asbal_rate() {
  local n=$1 steps=$2
  "$ASBAL" bench --n "$n" --mode elastic --threads 1 --cycles "$steps" --warmup $((steps / 5 > 5 ? steps / 5 : 5)) \
    --repeats 1 --packing-dir "$DIR" | awk -v n="$n" '$1 == n { printf "%.6g %.6g\n", $6 * 1e6, $7 * 1e6 }'
}

printf '\n%8s %6s %12s %12s %7s %15s | %12s %12s %7s %15s\n' N steps "LAMMPS wall" "asbal wall" ratio "range" \
  "LAMMPS CPU" "asbal CPU" ratio "range"
for n in "${NS[@]}"; do
  steps=$((30000000 / n)); [ $steps -ge 100 ] || steps=100  # runs that span several list rebuilds of both codes
  acc="0 0 1e300 0 0 0 1e300 0"
  for ((k = 0; k < RUNS; ++k)); do
    read -r lw lc <<<"$(lammps_rate "$n" "$steps")"
    read -r aw ac <<<"$(asbal_rate "$n" "$steps")"
    echo "  run $((k + 1)) N=$n: LAMMPS $lw (CPU $lc), asbal $aw (CPU $ac) atom-steps/s" >&2
    acc=$(awk -v a="$acc" -v lw="$lw" -v aw="$aw" -v lc="$lc" -v ac="$ac" 'BEGIN { split(a, v, " ");
      rw = aw / lw; rc = ac / lc
      printf "%s %s %s %s %s %s %s %s", (lw > v[1] ? lw : v[1]), (aw > v[2] ? aw : v[2]), (rw < v[3] ? rw : v[3]),
        (rw > v[4] ? rw : v[4]), (lc > v[5] ? lc : v[5]), (ac > v[6] ? ac : v[6]), (rc < v[7] ? rc : v[7]), (rc > v[8] ? rc : v[8]) }')
  done
  awk -v n="$n" -v s="$steps" -v a="$acc" 'BEGIN { split(a, v, " ");
    printf "%8d %6d %12.4g %12.4g %7.3f %6.3f .. %-6.3f | %12.4g %12.4g %7.3f %6.3f .. %-6.3f\n", n, s,
      v[1], v[2], v[2] / v[1], v[3], v[4], v[5], v[6], v[6] / v[5], v[7], v[8] }'
done
echo "(best of $RUNS alternating runs each, 1 thread; ratio = asbal/LAMMPS of the bests; range: the ratio of each"
echo " alternating pair; CPU: atom-steps per CPU-second of the run)"

# Pressure check: no contact damping in either code (asbal's damping sees the affine velocity of the
# strain, LAMMPS's does not), the same strain of every edge applied over the same steps.
SCALE=$(awk -v e="$STRAIN" 'BEGIN { printf "%.17g", 1 + e }')
log="$DIR/lammps_strain_$STRAIN_N.log"
"$LMP" -nocite -screen none -log "$log" -in "$HERE/lammps/in.strain.lmp" -var data "$DIR/packing_$STRAIN_N.data" \
  -var kn "$KN" -var kt "$KT" -var gn 0 -var gt 0 -var dt "$DT" -var scale "$SCALE" -var steps "$STRAIN_STEPS" >/dev/null
read -r LP0 LP1 <<<"$(awk '/^ *Step/ { on = 1; next } on && $1 ~ /^[0-9]+$/ { v[++k] = $2 } /^Loop time/ { on = 0 }
  END { print v[1], v[k] }' "$log")"
line=$("$ASBAL" bench --n "$STRAIN_N" --strain "$STRAIN" --cycles "$STRAIN_STEPS" --restitution 0 --packing-dir "$DIR")
read -r AP0 AP0X AP1 AP1X <<<"$(echo "$line" | sed 's/[()]//g' | awk '{ print $11, $14, $16, $19 }')"
echo
echo "mean pressure (Pa), N = $STRAIN_N, edges x $SCALE over $STRAIN_STEPS steps, no contact damping:"
awk -v l0="$LP0" -v l1="$LP1" -v a0="$AP0" -v a1="$AP1" -v x0="$AP0X" -v x1="$AP1X" 'BEGIN {
  printf "  before: LAMMPS %.6g  asbal %.6g (true branch vectors %.6g)\n", l0, a0, x0
  printf "  after:  LAMMPS %.6g  asbal %.6g (true branch vectors %.6g)\n", l1, a1, x1
  d = (x1 - l1) / l1; da = (a1 - l1) / l1
  printf "  difference after: %+.3f %% (true branch), %+.3f %% (ASBAL (Ra+Rb)n arm): %s\n", 100 * d, 100 * da,
    (d < 0.02 && d > -0.02 ? "within 2 %" : "NOT within 2 %")
  exit (d < 0.02 && d > -0.02) ? 0 : 1 }'
