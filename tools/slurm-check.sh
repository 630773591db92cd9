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
# 4. The cluster's state is its own: its first job is job 1.
# Afterwards no Slurm or munge process (not even a zombie: ps and pgrep list those) and
# no new file under /etc, /run or /var is left.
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

# One attempt of the README's command (log slurm-$1.log) in which the first hydrate
# triaxial test seen past a checkpoint has its Slurm job cancelled while it runs. Sets
# CANCELLED and TARGET; fails unless Snakemake reports the cancelled job and exits non-zero.
attempt_with_cancel() {
  local n=$1 smk ck id rel r sample variant rc=0
  CANCELLED= TARGET=
  "${SLURM_CMD[@]}" "${SMOKE[@]}" > "slurm-$n.log" 2>&1 &
  smk=$!
  while kill -0 $smk 2>/dev/null && [ -z "$CANCELLED" ]; do
    # Hydrate tests only: the clean ones can finish within the second between polls.
    for ck in results/smoke/r*/triaxial/*/k*.h5.checkpoint.h5; do
      [ -e "$ck" ] || continue
      TARGET=${ck%.checkpoint.h5}
      # The job's script names it as Snakemake's target job, rule:wildcards
      # (results/smoke/r<r>/triaxial/<sample>/<variant>.h5: r, sample, variant).
      rel=${TARGET#results/smoke/}
      r=${rel%%/*}
      sample=${rel#*/triaxial/}
      sample=${sample%%/*}
      variant=$(basename "$TARGET" .h5)
      for id in $(squeue -h -t running -o %i); do
        if scontrol write batch_script "$id" - 2>/dev/null |
            grep -qF -- "'triaxial:r=${r#r},sample=$sample,variant=$variant'"; then
          scancel "$id" && CANCELLED=$id
          break
        fi
      done
      [ -n "$CANCELLED" ] && break
    done
    sleep 1
  done
  [ -n "$CANCELLED" ] || fail "no triaxial job was caught past a checkpoint (see $PWD/slurm-$n.log)"
  wait $smk || rc=$?
  [ $rc -ne 0 ] || fail "snakemake exited 0 although job $CANCELLED was cancelled"
  grep -q "SLURM-job '$CANCELLED' failed, SLURM status is: 'CANCELLED'" "slurm-$n.log" ||
    fail "snakemake did not report job $CANCELLED as cancelled (slurm-$n.log)"
}

inside() {
  cd "$1"
  local t0 t1 t2 n log rule_log slurm_log
  t0=$(stamp)
  # The solver must have been stopped mid-run (SIGTERM: checkpoint kept, "interrupted" in
  # its log). If the cancel came after it had finished, Snakemake still fails the job, but
  # there is nothing to resume: try again with another test.
  for n in 1 2 3; do
    attempt_with_cancel $n
    rel=${TARGET#results/smoke/}                        # r<r>/triaxial/<sample>/<variant>.h5
    log=results/smoke/logs/${rel%.h5}.log
    if grep -q "interrupted; checkpoint" "$log" && [ -e "$TARGET.checkpoint.h5" ]; then break; fi
    say "attempt $n: job $CANCELLED was cancelled after its solver had finished; again"
    [ $n -lt 3 ] || fail "three cancels came too late to interrupt a triaxial test"
  done
  say "cancelled Slurm job $CANCELLED (triaxial ${TARGET#results/smoke/}) mid-run: $(grep -o 'interrupted; checkpoint.*' "$log")"
  n=$((n + 1))
  t1=$(stamp)
  "${SLURM_CMD[@]}" "${SMOKE[@]}" > "slurm-$n.log" 2>&1 || fail "the last attempt failed (see $PWD/slurm-$n.log)"
  t2=$(stamp)
  grep -q "(resumed from checkpoint)" "$log" || fail "$log does not show a resume from the checkpoint"
  say "resumed: $log: $(grep -m1 -o 'whole run: [0-9]* sittings' "$log")"
  say "slurm run: $((n - 1)) attempt(s) with a cancel $((t1 - t0)) s, the last attempt $((t2 - t1)) s"

  # A failing job: Snakemake must name the rule's log and the Slurm log.
  # (Targets before the options: with a profile, Snakemake 7 appends the profile's options
  # after the command line, so a `--` would turn them into targets.)
  echo "packing: {initial_porosity: 0.3}" > impossible.yaml   # too dense a start for 200 grains
  "${SLURM_CMD[@]}" results/slurm-fail/r1/packing/loose_1MPa.h5 "${SMOKE[@]}" impossible.yaml \
    --config preset=slurm-fail > slurm-fail.log 2>&1 && fail "the impossible packing succeeded"
  rule_log=results/slurm-fail/logs/r1/packing/loose_1MPa.log
  # Snakemake names the rule's log and the Slurm job's log on one line.
  slurm_log=$(grep -oE "log: $rule_log, \.snakemake/slurm_logs/rule_pack/[0-9]+\.log \(check log file" slurm-fail.log |
    head -n1 | cut -d' ' -f3)
  [ -n "$slurm_log" ] || fail "the error message does not name $rule_log and the Slurm log (slurm-fail.log)"
  [ -s "$slurm_log" ] || fail "$slurm_log is empty"
  grep -q "could place only" "$rule_log" || fail "$rule_log does not hold the solver's error"
  say "failed job reported with its logs: $rule_log ($(grep -o 'could place only.*' "$rule_log" | head -c 60)...), $slurm_log"

  # Job ids: a controller that started from state of an earlier cluster would go on from
  # that cluster's last id (finished jobs are kept a day: MinJobAge).
  local ids
  ids=$(scontrol -o show jobs | grep -o '^JobId=[0-9]*' | cut -d= -f2 | sort -n)
  [ "$(echo "$ids" | head -n1)" = 1 ] || fail "the cluster's first job is job $(echo "$ids" | head -n1), not 1"
  say "Slurm jobs $(echo "$ids" | head -n1) to $(echo "$ids" | tail -n1) ($(echo "$ids" | wc -l) jobs): the cluster started from no state"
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

  # At once: nothing left by the cluster, not even a process that has exited and not yet
  # been reaped (a zombie): tools/slurm-local.sh has returned, so each has left the table.
  left=$(ps -eo pid=,ppid=,stat=,comm= | awk '$4 ~ /^(munged|slurmctld|slurmd|slurmstepd|slurmscriptd)$/ {
    printf "%s %s (state %s, parent %s); ", $1, $4, $3, $2 }')
  [ -z "$left" ] || fail "processes left: $left"
  new=$(find /etc /run /var -newer "$marker" 2>/dev/null | grep -iE 'slurm|munge' || true)
  [ -z "$new" ] || fail "files left outside the cluster directory: $new"
  say "no slurm or munge process left, no new slurm or munge file under /etc, /run, /var"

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

  cd /
  rm -rf "$WORK"
  say "all checks passed"
}

if [ "${1:-}" = --inside ]; then inside "$2"; else outside; fi
exit
