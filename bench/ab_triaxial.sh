#!/usr/bin/env bash
# A/B comparison of two hydem binaries on a real triaxial scene (a seeded hydrate sample
# of the paper workflow, say), one thread each, A and B running at the same time on the
# two cores (then swapped), for ROUNDS rounds; prints the wall time of each run's
# stepping, the geometric mean of the per-round ratios B/A (over an even number of rounds
# each core runs each binary equally often, which cancels the cores' own difference:
# up to 25 % here at times), and whether the series of A and B are byte-identical.
# Why side by side: this VM moves absolute timings by up to 1.5x from one minute to the
# next (bench/log.md), so runs one after the other compare phases, not binaries; two
# processes running together see the same phase, and this VM gives two independent
# processes 2.00x one core (bench/machine_ceiling.sh). It is also how the paper workflow
# runs (threads: 1, two jobs side by side).
#   bash bench/ab_triaxial.sh BIN_A BIN_B STATE [rounds] [end_strain] [scene]
# e.g. bash bench/ab_triaxial.sh old/hydem build/hydem results/paper/seeding/loose_1MPa/k0.15.h5
# A_ARGS / B_ARGS add options to one side's command line, so one binary can be compared
# with and without a setting, e.g. B_ARGS="--set effects.coulomb_friction.spring_frame=project".
set -euo pipefail
cd "$(dirname "$0")/.."
A=$1
B=$2
STATE=$3
ROUNDS=${4:-4}
[ $((ROUNDS % 2)) -eq 0 ] || { echo "ab_triaxial: rounds must be even (each binary on each core)" >&2; exit 2; }
END=${5:-0.0005}
SCENE=${6:-config/scenes/triaxial_hydrate.yaml}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {  # side binary core [extra options]: the paper preset's hydrate settings (mass x10), 1 thread
  # shellcheck disable=SC2086  # $4 is a list of options
  taskset -c "$3" "$2" triaxial $4 --scene "$SCENE" --in "$STATE" --sigma3 1e6 --strain-rate 24.5 \
    --end-strain "$END" --record-every "$END" --set 'effects.mass_scaling={hydrate: 10}' --threads 1 --quiet \
    --overwrite --out "$tmp/$1.h5" --series "$tmp/$1.csv" --timing "$tmp/$1.timing.csv" > "$tmp/$1.log" 2>&1
}
for r in $(seq 1 "$ROUNDS"); do
  ca=$(( (r + 1) % 2 )); cb=$(( r % 2 ))
  run A "$A" $ca "${A_ARGS:-}" & pa=$!
  run B "$B" $cb "${B_ARGS:-}" & pb=$!
  wait $pa $pb
  echo "$(awk -F, '$1 == "total" { print $2 }' "$tmp/A.timing.csv") $(awk -F, '$1 == "total" { print $2 }' "$tmp/B.timing.csv")" >> "$tmp/walls"
  echo "round $r of $ROUNDS done (A on core $ca)" >&2
done
same=no; cmp -s "$tmp/A.csv" "$tmp/B.csv" && same=yes
/usr/bin/python3 - "$tmp/walls" "$A ${A_ARGS:-}" "$B ${B_ARGS:-}" "$same" "$(tail -2 "$tmp/B.timing.csv" | head -1)" <<'PY'
import statistics, sys
rows = [list(map(float, l.split())) for l in open(sys.argv[1])]
print(f"A = {sys.argv[2]}\nB = {sys.argv[3]}\n{sys.argv[5]}")
print("wall [s] A: " + " ".join(f"{a:.2f}" for a, _ in rows))
print("wall [s] B: " + " ".join(f"{b:.2f}" for _, b in rows))
q = [b / a for a, b in rows]
gm = statistics.geometric_mean(q)
print(f"time ratio B/A: geometric mean {gm:.3f} over {len(q)} rounds (single rounds {min(q):.3f}-{max(q):.3f}); "
      f"series byte-identical: {sys.argv[4]}")
PY
