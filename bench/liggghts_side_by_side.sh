#!/usr/bin/env bash
# hydem against LIGGGHTS 3.8 (Debian's package) on the same spheres: Hertz-Mindlin with
# tangential history, same materials, cell strain path, time step and neighbor skin
# (bench/liggghts_deck.py writes the deck and says what differs). Cases:
#  * sK (default s0.2 and s0.15): the seeded sample `hydem bench --seeded K` measures
#    first (the shipped packing seeded by hydem, hydrate friction at 50 % participation,
#    hydrate mass x10), saved by `hydem bench --write-seeded` and read by the deck with one
#    atom type per group; scene config/scenes/bench_seeded_strain_path.yaml;
#  * a: bench scene (a), the imported 1,300-grain packing; config/scenes/bench_strain_path.yaml.
# Both scenes prescribe the cell's strain path in place of the lateral stress servo
# LIGGGHTS lacks: with its lateral sides merely fixed, LIGGGHTS' packing unjams and keeps
# 2-7 % of its contacts, and its rate then times pairs that do not touch (this script's
# first version did that, 2026-12-17). The seeded scene also leaves out local damping,
# which LIGGGHTS lacks and which, in hydem, keeps about five times the contacts.
# Installs liggghts and an MPI launcher from Debian if missing — for this comparison only,
# never as a project dependency.
#   bash bench/liggghts_side_by_side.sh [rounds] [steps] [hydem binary] [cases]
#   e.g. bash bench/liggghts_side_by_side.sh 4 4000 build/hydem "s0.2 s0.15 a"
# Each round measures, and prints:
#  * one core each, side by side: LIGGGHTS on one rank and `hydem bench --threads 1` at
#    the same time, one per core, cores swapped every round (this VM moves single-run
#    timings by up to 1.5x from minute to minute and its two cores differ at times:
#    side by side both see the same phase, swapping cancels the cores' difference);
#    LIGGGHTS' step count follows the previous round's rates so both run about as long;
#  * two cores, back to back: LIGGGHTS on 1 and 2 ranks, `hydem bench --threads 1,2`,
#    and the cross-core hand-off latency hydem's bench measures.
# Rates are particle-steps/s over the timed steps (LIGGGHTS: its "Loop time" line), each
# with the mean number of contacts behind it (hydem: its bench's "contacts" column, sampled
# every 50 steps; LIGGGHTS: the deck's thermo lines, ten per run), and contact-steps/s.
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS=${1:-6}
STEPS=${2:-20000}
HYDEM=${3:-build/hydem}
CASES=${4:-s0.2 s0.15}
PACKING=data/sand1300_loose.txt
SCENE_A=config/scenes/bench_strain_path.yaml
SCENE_SEEDED=config/scenes/bench_seeded_strain_path.yaml
[ $((ROUNDS % 2)) -eq 0 ] || { echo "liggghts_side_by_side: rounds must be even (each code on each core)" >&2; exit 2; }
[ -x "$HYDEM" ] || { echo "liggghts_side_by_side: $HYDEM not found (bash tools/build.sh)" >&2; exit 2; }

missing=()
command -v liggghts > /dev/null || missing+=(liggghts)
command -v mpirun > /dev/null || missing+=(mpi-default-bin)
/usr/bin/python3 -c 'import yaml' 2> /dev/null || missing+=(python3-yaml)
if [ ${#missing[@]} -gt 0 ]; then
  echo "liggghts_side_by_side: installing ${missing[*]} (for this comparison only)" >&2
  apt-get update -qq > /dev/null
  apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi

# shellcheck source=bench/bench_output.sh
. bench/bench_output.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

lig_rate() {  # log -> particle-steps/s of the last run
  awk '/^Loop time of/ { t = $4; n = $9; a = $12 } END { if (t > 0) printf "%.4g\n", n * a / t }' "$1"
}
lig_contacts() {  # log -> mean contacts over the last run's thermo lines (contact/atom sums / 2)
  awk '/^ +Step +Atoms/ { n = 0; s = 0; on = 1; next } /^Loop time of/ { on = 0 }
       on && $1 ~ /^[0-9]+$/ { s += $3 / 2; n++ } END { if (n > 0) printf "%.0f\n", s / n }' "$1"
}
hyd_rate() { bench_field "$1" "$2" 2; }      # log threads -> particle-steps/s of the case
hyd_contacts() { bench_field "$1" "$2" 4; }  # log threads -> its mean contacts
PROBE=$(dirname "$HYDEM")/bench/core_handoff  # the cross-core hand-off before each sequential bench
[ -x "$PROBE" ] || { echo "liggghts_side_by_side: $PROBE not built (bash tools/build.sh)" >&2; exit 1; }

compare() {  # case -> rounds of the comparison, then its summary
  local case=$1 label dir="$tmp/$1" hyd_args deck_src
  mkdir -p "$dir"
  case $case in
    a)
      hyd_args=(--scene "$SCENE_A" --skip-seeded --hydrates 0)
      deck_src=(--packing "$PACKING" --scene "$SCENE_A")
      label="scene (a), 1,300 particles"
      ;;
    s*)
      local k=${case#s} delta
      hyd_args=(--seeded "$k" --seeded-only --seeded-scene "$SCENE_SEEDED" --hydrates 0)
      "$HYDEM" bench "${hyd_args[@]}" --write-seeded "$dir" --steps 1 --warmup 0 --threads 1 > "$dir/written.txt"
      delta=$(awk '/^seeded sample written:/ { print $NF; exit }' "$dir/written.txt" | tr -d ')')
      [ -n "$delta" ] && [ -f "$dir/seeded_k$k.h5" ] || { echo "liggghts_side_by_side: no seeded sample for k = $k" >&2; exit 1; }
      deck_src=(--state "$dir/seeded_k$k.h5" --scene "$SCENE_SEEDED" --friction "hydrate=$delta")
      label="seeded k = $k, $(awk '/ particles$/ { print $(NF - 1), "particles"; exit }' "$dir/written.txt"), hydrate friction $delta"
      cp "$dir/written.txt" "$dir/probe.txt"
      ;;
    *) echo "liggghts_side_by_side: unknown case '$case' (a, or sK for a seeded sample, e.g. s0.2)" >&2; exit 2 ;;
  esac
  [ -f "$dir/probe.txt" ] || "$HYDEM" bench "${hyd_args[@]}" --steps 1 --warmup 0 --threads 1 > "$dir/probe.txt"
  local DT SKIN
  read -r DT SKIN < <(bench_step_and_skin "$dir/probe.txt")
  [ -n "${DT:-}" ] || { echo "liggghts_side_by_side: no time step in hydem bench output" >&2; exit 1; }
  deck() {  # steps folder
    /usr/bin/python3 bench/liggghts_deck.py "${deck_src[@]}" --dt "$DT" --skin "$SKIN" --steps "$1" --out "$2"
  }
  deck "$STEPS" "$dir/seq"
  local LSTEPS=$STEPS r cl ch pl ph l1 h1 lc hc s1 s2 t1 t2
  echo
  echo "== $label"
  echo "particle-steps/s; contacts in brackets; per-contact ratio = (hydem/LIGGGHTS) of contact-steps/s"
  echo "round  cores  LIGGGHTS-1core  hydem-1core  hydem/LIGGGHTS  per-contact | hand-off[ns]  L-1rank  L-2ranks  L-speed-up  h-1thr  h-2thr  h-speed-up"
  for r in $(seq 1 "$ROUNDS"); do
    cl=$(( (r + 1) % 2 )); ch=$(( r % 2 ))
    deck "$LSTEPS" "$dir/sbs"
    (cd "$dir/sbs" && taskset -c $cl liggghts -in in.bench > lig.log 2>&1) & pl=$!
    taskset -c $ch "$HYDEM" bench "${hyd_args[@]}" --steps "$STEPS" --threads 1 > "$dir/hyd_sbs.txt" & ph=$!
    wait $pl $ph
    l1=$(lig_rate "$dir/sbs/lig.log"); h1=$(hyd_rate "$dir/hyd_sbs.txt" 1)
    lc=$(lig_contacts "$dir/sbs/lig.log"); hc=$(hyd_contacts "$dir/hyd_sbs.txt" 1)
    LSTEPS=$(awk -v s="$STEPS" -v l="$l1" -v h="$h1" 'BEGIN { printf "%d\n", s * l / h }')
    (cd "$dir/seq" && liggghts -in in.bench > lig1.log 2>&1)
    (cd "$dir/seq" && mpirun --allow-run-as-root -np 2 --bind-to core liggghts -in in.bench > lig2.log 2>&1)
    "$PROBE" > "$dir/handoff.txt"
    "$HYDEM" bench "${hyd_args[@]}" --steps "$STEPS" --threads 1,2 > "$dir/hyd_seq.txt"
    s1=$(lig_rate "$dir/seq/lig1.log"); s2=$(lig_rate "$dir/seq/lig2.log")
    t1=$(hyd_rate "$dir/hyd_seq.txt" 1); t2=$(hyd_rate "$dir/hyd_seq.txt" 2)
    [ -n "$lc" ] && [ -n "$hc" ] || { echo "liggghts_side_by_side: no contact count in the logs" >&2; exit 1; }
    echo "$r $cl/$ch $l1 $h1 $s1 $s2 $t1 $t2 $(bench_handoff "$dir/handoff.txt") $lc $hc" >> "$dir/rows"
    awk -v r="$r" -v c="L$cl/h$ch" -v l1="$l1" -v h1="$h1" -v s1="$s1" -v s2="$s2" -v t1="$t1" -v t2="$t2" \
      -v lc="$lc" -v hc="$hc" -v ho="$(bench_handoff "$dir/handoff.txt")" 'BEGIN {
      printf "%5d  %5s  %7.4g [%5d]  %6.4g [%5d]  %14.3f  %11.3f | %12s  %7.4g  %8.4g  %10.2f  %6.4g  %6.4g  %10.2f\n",
        r, c, l1, lc, h1, hc, h1 / l1, (h1 * hc) / (l1 * lc), ho, s1, s2, s2 / s1, t1, t2, t2 / t1 }'
  done
  /usr/bin/python3 - "$dir/rows" "$STEPS" "$label" <<'PY'
import statistics as st, sys
rows = [l.split() for l in open(sys.argv[1])]
col = lambda k: [float(r[k]) for r in rows]
l1, h1, s1, s2, t1, t2 = (col(k) for k in range(2, 8))
lc, hc = col(9), col(10)
gm = st.geometric_mean([h / l for h, l in zip(h1, l1)])
per_contact = [(h * b) / (l * a) for h, l, a, b in zip(h1, l1, lc, hc)]
print(f"\n{sys.argv[3]}, {sys.argv[2]} timed steps per hydem run; medians over {len(rows)} rounds [M particle-steps/s]")
print(f"one core each, side by side: LIGGGHTS {st.median(l1)/1e6:.2f}, hydem {st.median(h1)/1e6:.2f}; "
      f"hydem / LIGGGHTS geometric mean {gm:.3f} (rounds {min(h/l for h, l in zip(h1, l1)):.3f}-{max(h/l for h, l in zip(h1, l1)):.3f})")
print(f"mean contacts behind those rates: LIGGGHTS {st.median(lc):.0f}, hydem {st.median(hc):.0f} (medians); "
      f"per contact-step hydem / LIGGGHTS geometric mean {st.geometric_mean(per_contact):.3f} "
      f"(rounds {min(per_contact):.3f}-{max(per_contact):.3f})")
print(f"back to back: LIGGGHTS 1 rank {st.median(s1)/1e6:.2f}, 2 ranks {st.median(s2)/1e6:.2f} "
      f"(speed-up median {st.median([b/a for a, b in zip(s1, s2)]):.2f}); "
      f"hydem 1 thread {st.median(t1)/1e6:.2f}, 2 threads {st.median(t2)/1e6:.2f} "
      f"(speed-up median {st.median([b/a for a, b in zip(t1, t2)]):.2f})")
PY
}

for c in $CASES; do compare "$c"; done
