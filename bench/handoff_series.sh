#!/usr/bin/env bash
# Scene (a)'s 2-thread speed-up next to the cross-core hand-off latency
# (build/bench/core_handoff) measured right before and after the bench, repeated over time:
# on this VM both move with the machine's phase, and a series shows whether they move
# together (bench/log.md). One line per run.
#   bash bench/handoff_series.sh [runs] [seconds between runs] [steps] [binary]
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-10}
GAP=${2:-120}
STEPS=${3:-3000}
BIN=${4:-build/hydem}
# shellcheck source=bench/bench_output.sh
. bench/bench_output.sh
PROBE=$(dirname "$BIN")/bench/core_handoff
[ -x "$PROBE" ] || { echo "handoff_series: $PROBE not built (bash tools/build.sh)" >&2; exit 1; }
out=$(mktemp); before=$(mktemp); after=$(mktemp)
trap 'rm -f "$out" "$before" "$after"' EXIT
echo "time      hand-off before [ns]  after [ns]  (a) 1 thread [M/s]  2 threads [M/s]  speed-up"
for r in $(seq 1 "$RUNS"); do
  t=$(date +%H:%M:%S)
  "$PROBE" > "$before"
  "$BIN" bench --steps "$STEPS" --skip-seeded --hydrates 0 --threads 1,2 > "$out" 2>/dev/null
  "$PROBE" > "$after"
  awk -v t="$t" -v before="$(bench_handoff "$before")" -v after="$(bench_handoff "$after")" \
    -v one="$(bench_field "$out" 1 2)" -v two="$(bench_field "$out" 2 2)" 'BEGIN {
    printf "%s  %20s  %10s  %18.2f  %15.2f  %8.2f\n", t, before, after, one / 1e6, two / 1e6, two / one }'
  [ "$r" -lt "$RUNS" ] && sleep "$GAP"
done
