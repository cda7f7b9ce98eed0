#!/usr/bin/env bash
# Times a 40-variant sweep (bench/sweep_bench.yaml) with --jobs 1 and --jobs N (default 2), reports
# the speed-up and the machine's load, and checks that the collected results are identical
# (results.csv without wall_time_s, its last column).
#   bench/sweep_bench.sh [PATH/TO/clever] [N]
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
exe=${1:-$src/build/tools/clever}
jobs=${2:-2}
work=$(mktemp -d /tmp/clever_sweep_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }
load() { cut -d' ' -f1-3 /proc/loadavg; }

echo "cores: $(nproc); load before: $(load)"
t0=$(now)
"$exe" sweep "$src/bench/sweep_bench.yaml" --jobs 1 --out "$work/j1" > "$work/j1.log"
t1=$(now)
echo "load between: $(load)"
"$exe" sweep "$src/bench/sweep_bench.yaml" --jobs "$jobs" --out "$work/jN" > "$work/jN.log"
t2=$(now)
echo "load after: $(load)"
strip() { sed 's/,[^,]*$//' "$1"; }
if diff -q <(strip "$work/j1/results.csv") <(strip "$work/jN/results.csv") > /dev/null; then
  same="identical"
else
  same="DIFFERENT"
fi
rows=$(($(wc -l < "$work/j1/results.csv") - 1))
# Control: what the machine gives two processes at once right now, without the sweep (two runs one
# after the other, then both at once). Under other load this bounds what --jobs 2 can show.
one="$exe run $src/scenarios/demo_push.yaml --set duration_s=8 --set expect=[] --quiet"
c0=$(now)
$one --out "$work/c1" && $one --out "$work/c2"
c1=$(now)
$one --out "$work/c3" & $one --out "$work/c4"
wait
c2=$(now)
awk -v a="$c0" -v b="$c1" -v c="$c2" 'BEGIN {
  printf "control: two clever runs in sequence %.2f s, at once %.2f s: the machine allows %.2fx\n",
         b - a, c - b, (b - a) / (c - b) }'
echo "load at the end: $(load)"
awk -v a="$t0" -v b="$t1" -v c="$t2" -v n="$jobs" -v rows="$rows" -v same="$same" 'BEGIN {
  j1 = b - a; jn = c - b;
  printf "%d variants: --jobs 1 %.2f s, --jobs %d %.2f s, speed-up %.2fx; collected results %s\n",
         rows, j1, n, jn, j1 / jn, same }'
[ "$same" = identical ]
