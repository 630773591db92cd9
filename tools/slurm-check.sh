#!/usr/bin/env bash
# The README's cluster command, checked end to end on a single-node Slurm on this machine
# (tools/slurm-local.sh), in a scratch copy of this checkout (tracked and untracked files,
# and build/hydem). Run it whenever the workflow or workflow/profiles/slurm changes:
#   bash tools/slurm-check.sh
# 1. The smoke preset through `snakemake --profile workflow/profiles/slurm`, unchanged
#    (the local partition is named `compute`, as in the profile), is byte-identical to
#    a local `snakemake --cores 2` run of the same preset: figures, summary, states, series.
# 2. A triaxial job cancelled with scancel mid-run fails the first attempt; given again,
#    the command resumes that test from its checkpoint.
# 3. A job that fails (a packing asked for an impossible initial porosity) is reported
#    with its log path and its Slurm log path.
# Afterwards no Slurm or munge process and no new file under /etc, /run or /var is left.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SMOKE=(--configfile config/smoke.yaml)
SLURM_CMD=(snakemake --profile workflow/profiles/slurm)   # the README's command
LOCAL_CMD=(snakemake --cores 2)

say() { echo "slurm-check: $*"; }
fail() { echo "slurm-check: FAILED: $*" >&2; exit 1; }
stamp() { date +%s; }

# Whole functions, so that bash has read all of this before it runs any of it (an edit
# during the long run cannot change what runs).

# ---- inside the cluster (SLURM_CONF set by tools/slurm-local.sh run)
inside() {
  cd "$1"
  local t0 t1 t2 smk cancelled target sample variant ck id rc log rule_log slurm_log
  t0=$(stamp)
  "${SLURM_CMD[@]}" "${SMOKE[@]}" > slurm-1.log 2>&1 &
  smk=$!
  # Cancel the first triaxial test seen past a checkpoint, while it still runs.
  cancelled= target=
  while kill -0 $smk 2>/dev/null && [ -z "$cancelled" ]; do
    for ck in results/smoke/triaxial/*/*.h5.checkpoint.h5; do
      [ -e "$ck" ] || continue
      target=${ck%.checkpoint.h5}
      # The job's script names it as Snakemake's target job, rule:wildcards.
      sample=${target#results/smoke/triaxial/}
      sample=${sample%%/*}
      variant=$(basename "$target" .h5)
      for id in $(squeue -h -t running -o %i); do
        if scontrol write batch_script "$id" - 2>/dev/null |
            grep -qF -- "'triaxial:sample=$sample,variant=$variant'"; then
          scancel "$id" && cancelled=$id
          break
        fi
      done
      [ -n "$cancelled" ] && break
    done
    sleep 1
  done
  [ -n "$cancelled" ] || fail "no triaxial job was caught past a checkpoint (see $PWD/slurm-1.log)"
  say "cancelled Slurm job $cancelled (triaxial ${target#results/smoke/triaxial/}) past its checkpoint"
  rc=0; wait $smk || rc=$?
  [ $rc -ne 0 ] || fail "snakemake exited 0 although job $cancelled was cancelled"
  grep -q "SLURM-job '$cancelled' failed, SLURM status is: 'CANCELLED'" slurm-1.log ||
    fail "snakemake did not report job $cancelled as cancelled (slurm-1.log)"
  t1=$(stamp)
  "${SLURM_CMD[@]}" "${SMOKE[@]}" > slurm-2.log 2>&1 || fail "the second attempt failed (see $PWD/slurm-2.log)"
  t2=$(stamp)
  log=results/smoke/logs/triaxial/${target#results/smoke/triaxial/}
  log=${log%.h5}.log
  grep -q "(resumed from checkpoint)" "$log" || fail "$log does not show a resume from the checkpoint"
  say "resumed: $log: $(grep -m1 -o 'whole run: [0-9]* sittings' "$log" || grep -m1 'resumed' "$log")"
  say "slurm run: first attempt $((t1 - t0)) s (until the cancelled job failed it), second $((t2 - t1)) s"

  # A failing job: Snakemake must name the rule's log and the Slurm log.
  # (Targets before the options: with a profile, Snakemake 7 appends the profile's options
  # after the command line, so a `--` would turn them into targets.)
  echo "packing: {initial_porosity: 0.3}" > impossible.yaml   # too dense a start for 200 grains
  "${SLURM_CMD[@]}" results/slurm-fail/packing/loose_1MPa.h5 "${SMOKE[@]}" impossible.yaml \
    --config preset=slurm-fail > slurm-fail.log 2>&1 && fail "the impossible packing succeeded"
  rule_log=results/slurm-fail/logs/packing/loose_1MPa.log
  # Snakemake names the rule's log and the Slurm job's log on one line.
  slurm_log=$(grep -oE "log: $rule_log, \.snakemake/slurm_logs/rule_pack/[0-9]+\.log \(check log file" slurm-fail.log |
    head -n1 | cut -d' ' -f3)
  [ -n "$slurm_log" ] || fail "the error message does not name $rule_log and the Slurm log (slurm-fail.log)"
  [ -s "$slurm_log" ] || fail "$slurm_log is empty"
  grep -q "could place only" "$rule_log" || fail "$rule_log does not hold the solver's error"
  say "failed job reported with its logs: $rule_log ($(grep -o 'could place only.*' "$rule_log" | head -c 60)...), $slurm_log"
}

# ---- outside: scratch copy, local reference run, the cluster, comparison, leftovers
outside() {
  local WORK t0 t1 t2 marker n differ extra left new f rel
  [ "$(id -u)" -eq 0 ] || fail "run as root (tools/slurm-local.sh starts daemons)"
  [ -x "$ROOT/build/hydem" ] || bash "$ROOT/tools/build.sh"
  bash "$ROOT/tools/slurm-local.sh" install
  WORK=$(mktemp -d /tmp/hydem-slurm-check.XXXXXX)
  chmod 755 "$WORK"
  mkdir "$WORK/repo" "$WORK/repo/build"
  (cd "$ROOT" && git ls-files -z -co --exclude-standard | tar -c --null -T - -f -) | tar -x -C "$WORK/repo"
  cp "$ROOT/build/hydem" "$WORK/repo/build/"
  cd "$WORK/repo"
  say "scratch copy in $WORK/repo"

  t0=$(stamp)
  "${LOCAL_CMD[@]}" "${SMOKE[@]}" > "$WORK/local.log" 2>&1 || fail "the local smoke run failed (see $WORK/local.log)"
  t1=$(stamp)
  say "local run: $((t1 - t0)) s"
  mv results/smoke "$WORK/local-smoke"
  rm -rf .snakemake

  marker=$WORK/marker
  touch "$marker"
  t1=$(stamp)
  bash "$ROOT/tools/slurm-local.sh" run bash "$ROOT/tools/slurm-check.sh" --inside "$WORK/repo"
  t2=$(stamp)
  say "cluster check (start, both attempts, failing job, stop): $((t2 - t1)) s"

  # Every result file byte for byte; wall times and logs differ by nature.
  n=0 differ=()
  while IFS= read -r -d '' f; do
    rel=${f#"$WORK/local-smoke/"}
    case "$rel" in logs/*|*timing.csv|postprocess/summary.md) continue ;; esac
    n=$((n + 1))
    cmp -s "$f" "results/smoke/$rel" || differ+=("$rel")
  done < <(find "$WORK/local-smoke" -type f -print0)
  extra=$(cd results/smoke && find . -type f ! -path './logs/*' | sed 's|^\./||' | while read -r rel; do
    [ -e "$WORK/local-smoke/$rel" ] || echo "$rel"; done)
  [ ${#differ[@]} -eq 0 ] || fail "differ from the local run: ${differ[*]}"
  [ -z "$extra" ] || fail "only in the Slurm run: $extra"
  [ -s results/smoke/postprocess/summary.csv ] && ls results/smoke/figures/fig12.png >/dev/null
  say "identical to the local run: $n files ($(ls results/smoke/figures/*.png | wc -l) PNG figures, $(ls results/smoke/figures/*.pdf | wc -l) PDF, postprocess/summary.csv)"

  # Nothing left behind by the cluster.
  left=$(ps -eo pid=,comm= | awk '$2 ~ /^(munged|slurmctld|slurmd|slurmstepd|slurmscriptd)$/')
  [ -z "$left" ] || fail "processes left: $left"
  new=$(find /etc /run /var -newer "$marker" 2>/dev/null | grep -iE 'slurm|munge' || true)
  [ -z "$new" ] || fail "files left outside the cluster directory: $new"
  say "no slurm or munge process left, no new slurm or munge file under /etc, /run, /var"
  cd /
  rm -rf "$WORK"
  say "all checks passed"
}

if [ "${1:-}" = --inside ]; then inside "$2"; else outside; fi
exit
