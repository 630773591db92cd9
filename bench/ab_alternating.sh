#!/usr/bin/env bash
# A/B of two hydem binaries (or one binary with and without options) on `hydem bench`,
# 1 thread, both pinned to the same core and alternated A, B, A, B ... in short runs, so
# that this VM's slow phase changes (minutes) fall on both alike; prints the medians and
# the median and geometric mean of the per-round time ratios B/A, and each round with the
# cores' line hand-off before and after it (build/bench/core_handoff, when built: on this
# VM the pair of cores changes from minute to minute). The same binary against itself
# gave a median of 1.01 (bench/log.md).
#   A_ARGS=... B_ARGS=... [THREADS=n] bash bench/ab_alternating.sh BIN_A BIN_B [rounds] [steps] [cores]
# (THREADS, default 1: the thread count of both sides; cores, default 0: a taskset list
# such as 0,1 for 2 threads)
# e.g. B_ARGS="--set effects.coulomb_friction.spring_frame=project" \
#        bash bench/ab_alternating.sh build/hydem build/hydem 16 5000
# Both sides get --skip-seeded --hydrates 0 (scene (a)) unless BENCH_ARGS says otherwise.
# MIN_HANDOFF=ns (2 threads): run a round only when the cores' hand-off is at least that
# (a distant pair; waits, polling every 10 s, up to 30 minutes a round) and keep it only if
# it still is after the round.
set -euo pipefail
cd "$(dirname "$0")/.."
A=$1
B=$2
ROUNDS=${3:-16}
STEPS=${4:-5000}
CORE=${5:-0}
# shellcheck source=bench/bench_output.sh
. bench/bench_output.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
wall() {  # binary, extra args -> wall seconds of the first scene's row
  # shellcheck disable=SC2086  # the *_ARGS are lists of options
  taskset -c "$CORE" "$1" bench ${BENCH_ARGS:---skip-seeded --hydrates 0} --steps "$STEPS" --threads "${THREADS:-1}" $2 > "$tmp/out.txt"
  bench_field "$tmp/out.txt" "${THREADS:-1}" 5
}
handoff() {  # the cores' median line hand-off [ns] now, or - without the probe
  if [ -x build/bench/core_handoff ]; then
    build/bench/core_handoff > "$tmp/handoff.txt"
    bench_handoff "$tmp/handoff.txt"
  else
    echo -
  fi
}
distant_now() {  # sets h; true when no MIN_HANDOFF is asked for or the hand-off reaches it
  h=$(handoff)
  [ -z "${MIN_HANDOFF:-}" ] || { [ "$h" != - ] && [ "$h" -ge "$MIN_HANDOFF" ]; }
}
if [ -n "${MIN_HANDOFF:-}" ] && [ ! -x build/bench/core_handoff ]; then
  echo "MIN_HANDOFF needs build/bench/core_handoff (build the project first)" >&2
  exit 2
fi
r=0
while [ "$r" -lt "$ROUNDS" ]; do
  waited=0
  until distant_now; do
    [ "$waited" -ge 1800 ] && { echo "no hand-off >= $MIN_HANDOFF ns in 30 minutes; stopping" >&2; break 2; }
    sleep 10
    waited=$((waited + 10))
  done
  row="$(wall "$A" "${A_ARGS:-}") $(wall "$B" "${B_ARGS:-}") $h"
  h_after=$(handoff)
  if [ -n "${MIN_HANDOFF:-}" ] && { [ "$h_after" = - ] || [ "$h_after" -lt "$MIN_HANDOFF" ]; }; then
    echo "round dropped: hand-off $h -> $h_after ns" >&2
    continue
  fi
  echo "$row $h_after" >> "$tmp/walls"
  r=$((r + 1))
done
[ -s "$tmp/walls" ] || { echo "no rounds" >&2; exit 1; }
/usr/bin/python3 - "$tmp/walls" "$A ${A_ARGS:-}" "$B ${B_ARGS:-}" <<'PY'
import statistics as st, sys
lines = [l.split() for l in open(sys.argv[1])]
rows = [(float(l[0]), float(l[1])) for l in lines]
q = [b / a for a, b in rows]
print(f"A = {sys.argv[2]}\nB = {sys.argv[3]}")
# Per round, with the cores' hand-off before and after it (on this VM the pair of cores
# changes from minute to minute, and 2-thread times with it).
for k, (l, (a, b)) in enumerate(zip(lines, rows), 1):
    print(f"  round {k}: A {a:.3f} s, B {b:.3f} s, B/A {b / a:.3f}, hand-off {l[2]} -> {l[3]} ns")
print(f"wall [s] medians: A {st.median([a for a, _ in rows]):.3f}, B {st.median([b for _, b in rows]):.3f}; "
      f"time ratio B/A per round: median {st.median(q):.3f}, geometric mean {st.geometric_mean(q):.3f}, "
      f"range {min(q):.3f}-{max(q):.3f} ({len(q)} rounds)")
PY
