#!/usr/bin/env bash
# The paper-scale reference run, figure by figure: for each figure target (default: all of
# them, cheapest first) it runs the README's main job for that target, then copies what
# the figure is made of into results/reference/paper/ (tracked by git): the figure PNGs,
# every finished run's series CSV at its recorded resolution (series/r<N>/<sample>/), the
# summary, ensemble and paper-vs-ours once `all` has run, and PROVENANCE.md (commit, date,
# machine, command and the wall time read from the workflow's own benchmark files). No
# state files: they are large and regenerate from the same commit bit for bit.
#
# Usage: bash tools/reference-run.sh [target ...]     (targets: fig04 ... fig12, all)
# A target may join several with '+' (fig11+fig10+fig12): they run in one invocation, so a
# long job of one keeps no core idle while the other's jobs wait. REFERENCE_SNAKEMAKE_ARGS
# go to each invocation (e.g. "--rerun-triggers mtime" when the checkout moved to a later
# commit whose workflow passes new parameters to jobs that already finished).
# A sitting that stops is resumed by giving the command again (the main job resumes its
# runs from their checkpoints); what is collected is whatever has finished.
# `bash tools/reference-run.sh --collect` runs nothing: it collects what has finished so
# far (e.g. from a second shell while a long joined target runs, to commit each figure as
# it appears) and lists it in targets.txt as "collected while running".
set -euo pipefail
cd "$(dirname "$0")/.."
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fig04 fig05 fig06 fig07 fig08 fig11 fig10 fig12 fig09 all)
RES=results/paper
REF=results/reference/paper

figures_in() {  # the figure names (fig04 ...) of the PNGs in a folder, on one line
  (cd "$1" 2> /dev/null && ls ./*.png 2> /dev/null | sed 's|./||; s|.png||' | tr '\n' ' ') || true
}

collect() {
  mkdir -p "$REF/figures" "$REF/series" "$REF/postprocess"
  cp -p "$RES"/figures/*.png "$REF/figures/" 2> /dev/null || true
  for csv in "$RES"/r*/triaxial/*/*.csv; do
    [ -e "$csv" ] || continue
    local sample r; sample=$(basename "$(dirname "$csv")")
    r=$(basename "$(dirname "$(dirname "$(dirname "$csv")")")")
    # only finished runs (Snakemake writes a job's benchmark file when the job ends); a
    # running one's series is still growing
    [ -e "$RES/logs/$r/triaxial/$sample/$(basename "$csv" .csv).time.tsv" ] || continue
    mkdir -p "$REF/series/$r/$sample"
    cp -p "$csv" "$REF/series/$r/$sample/"
  done
  for f in summary.csv ensemble.csv summary.md paper-vs-ours.md; do
    [ -e "$RES/postprocess/$f" ] && cp -p "$RES/postprocess/$f" "$REF/postprocess/"
  done
  {
    echo "# Provenance of the reference run"
    echo
    echo "- checkout when collected: $(git rev-parse HEAD)$(git diff --quiet HEAD -- solver workflow config paper_figures || echo ' (with local changes)')"
    echo "- collected: $(date -u '+%Y-%m-%d %H:%M UTC')"
    echo "- machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)"
    sed 's/^/- command: /' "$REF/commands.txt"   # one line per sitting whose command differed
    echo "- figures present: $(figures_in "$REF/figures")"
    echo
    echo "Each target, the commit that made it and when it finished:"
    echo
    echo "| target | commit | finished |"
    echo "|---|---|---|"
    cat "$REF/targets.txt"
    echo
    echo "Wall time, from the workflow's benchmark files (\`/usr/bin/python3 tools/main_job_time.py\`):"
    echo
    echo '```'
    /usr/bin/python3 tools/main_job_time.py --preset paper 2>&1 || true
    echo '```'
  } > "$REF/PROVENANCE.md"
}

if [ "${targets[0]:-}" = "--collect" ]; then
  mkdir -p "$REF"
  echo "| (collected while running: $(figures_in "$RES/figures")) | $(git rev-parse --short HEAD) | $(date -u '+%Y-%m-%d %H:%M UTC') |" >> "$REF/targets.txt"
  collect
  echo "reference-run: collected what has finished"
  exit 0
fi

mkdir -p "$REF"
command="\`bash tools/reference-run.sh ${targets[*]}\` (each target through \`bash tools/run-main.sh <target>\`)${REFERENCE_SNAKEMAKE_ARGS:+, with snakemake arguments \`$REFERENCE_SNAKEMAKE_ARGS\`}"
grep -qxF -- "$command" "$REF/commands.txt" 2> /dev/null || echo "$command" >> "$REF/commands.txt"
for t in "${targets[@]}"; do
  echo "reference-run: target $t ($(date -u '+%H:%M:%S'))"
  # shellcheck disable=SC2086  # both split on purpose: '+' joins targets, the args are words
  bash tools/run-main.sh ${t//+/ } ${REFERENCE_SNAKEMAKE_ARGS:-}
  echo "| $t | $(git rev-parse --short HEAD) | $(date -u '+%Y-%m-%d %H:%M UTC') |" >> "$REF/targets.txt"
  collect
  echo "reference-run: collected after $t"
done
