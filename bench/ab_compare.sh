#!/usr/bin/env bash
# Interleaved A/B comparison of two hydem binaries with `hydem bench`: A, B, A, B, ...
# for ROUNDS rounds, then the median particle-steps/s of each binary per scene and thread
# count. Interleaving spreads this VM's slow drifts over both; medians drop outliers
# (single runs here vary by up to 1.5x). Run it on an otherwise idle machine.
#   bash bench/ab_compare.sh BIN_A BIN_B [rounds] [steps] [threads...]
# BENCH_ARGS adds bench options, e.g. BENCH_ARGS="--skip-seeded --hydrates 0" for scene (a) alone.
set -euo pipefail
cd "$(dirname "$0")/.."
A=$1
B=$2
ROUNDS=${3:-6}
STEPS=${4:-1000}
shift $(( $# < 4 ? $# : 4 ))
THREADS=("$@")
[ ${#THREADS[@]} -eq 0 ] && THREADS=(1 2)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

for r in $(seq 1 "$ROUNDS"); do
  for side in A B; do
    bin=$A; [ $side = B ] && bin=$B
    # Rows of the table: thread count, particle-steps/s, ...; each scene's rows follow its
    # header line "(tag) ...": the seeded samples (s0.2), (s0.15), then (a) and (b).
    # shellcheck disable=SC2086  # BENCH_ARGS is a list of options
    "$bin" bench --threads "${THREADS[@]}" --steps "$STEPS" ${BENCH_ARGS:-} 2>/dev/null |
      awk -v side=$side '$1 ~ /^\(.*\)$/ { scene = substr($1, 2, length($1) - 2) }
        $1 ~ /^[0-9]+$/ && $2 ~ /^[0-9.e+]+$/ { print side, scene, $1, $2 }' >> "$tmp/rates"
  done
  echo "round $r of $ROUNDS done" >&2
done

/usr/bin/python3 - "$tmp/rates" "$A" "$B" <<'EOF'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
print(f"A = {sys.argv[2]}\nB = {sys.argv[3]}")
print("scene threads   median A [M p-steps/s]   median B   B/A    (runs each)")
scenes = list(dict.fromkeys(r[1] for r in rows))  # in the bench's order
for scene in scenes:
    for t in sorted({r[2] for r in rows if r[1] == scene}, key=int):
        a = [float(r[3]) for r in rows if r[:3] == ["A", scene, t]]
        b = [float(r[3]) for r in rows if r[:3] == ["B", scene, t]]
        ma, mb = statistics.median(a), statistics.median(b)
        print(f"  ({scene:>5})   {t:>3}      {ma / 1e6:10.3f}            {mb / 1e6:8.3f}   {mb / ma:5.3f}  ({len(a)})")
med = lambda side, scene, t: statistics.median(float(r[3]) for r in rows if r[:3] == [side, scene, t])
for scene in scenes:
    ts = {r[2] for r in rows if r[1] == scene}
    if {"1", "2"} <= ts:
        print(f"  ({scene}) 2-thread speed-up (median 2 / median 1): A {med('A', scene, '2') / med('A', scene, '1'):.2f}, "
              f"B {med('B', scene, '2') / med('B', scene, '1'):.2f}")
EOF
