#!/usr/bin/env bash
# What two cores of this machine can give at all: the single-thread benchmark of scene (a)
# run alone, then two copies side by side (independent processes, nothing shared but the
# hardware). The ratio of the side-by-side rate to the alone rate bounds any 2-thread
# speed-up of the solver from above: threads also share data, processes do not.
#   bash bench/machine_ceiling.sh [build/hydem] [steps]
# Run it on an idle machine; it prints the rates and the ceiling.
set -euo pipefail
cd "$(dirname "$0")/.."
HYDEM=${1:-build/hydem}
STEPS=${2:-3000}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# shellcheck source=bench/bench_output.sh
. bench/bench_output.sh
rate() { bench_field "$1" 1 2; }  # particle-steps/s of the 1-thread scene (a) row

"$HYDEM" bench --threads 1 --skip-seeded --hydrates 0 --steps "$STEPS" > "$tmp/alone.txt"
"$HYDEM" bench --threads 1 --skip-seeded --hydrates 0 --steps "$STEPS" > "$tmp/pair1.txt" &
"$HYDEM" bench --threads 1 --skip-seeded --hydrates 0 --steps "$STEPS" > "$tmp/pair2.txt" &
wait
alone=$(rate "$tmp/alone.txt")
p1=$(rate "$tmp/pair1.txt")
p2=$(rate "$tmp/pair2.txt")
awk -v a="$alone" -v p="$p1" -v q="$p2" 'BEGIN {
  printf "scene (a), 1 thread, alone:        %.4g particle-steps/s\n", a
  printf "two copies side by side, each:     %.4g and %.4g particle-steps/s\n", p, q
  printf "machine ceiling for 2 cores:       %.2f x one core (sum of the pair / alone)\n", (p + q) / a
}'
